#include "bench/io/json_reader.h"

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "bench/io/files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"

namespace eodbench {

nlohmann::json ReadJsonFile(const std::filesystem::path& path) {
  return ParseJsonText(ReadTextFile(path), path.string());
}

namespace {

// Follows the parser's events to refuse what nlohmann would accept silently: nesting deeper
// than kMaxJsonDepth, and a key given twice in one object (nlohmann keeps the last one, so a
// forgotten earlier value would be ignored without a word). Knows the dotted path of where it
// is, for the message.
class StrictJson {
 public:
  explicit StrictJson(const std::string& file) : file_(file) {}

  bool operator()(int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (depth >= kMaxJsonDepth) {  // depth counts from 0
      throw InputError(
          file_, "",
          "expected JSON nested at most " + std::to_string(kMaxJsonDepth) + " levels deep");
    }
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        frames_.push_back({event == Event::object_start, ElementPath(), {}, {}, 0});
        break;
      case Event::key: {
        Frame& object = frames_.back();
        object.key = parsed.get<std::string>();
        if (!object.keys.insert(object.key).second) {
          throw InputError(file_, Join(object.path, object.key),
                           "appears twice in one object; expected each key once");
        }
        break;
      }
      case Event::value:
        (void)ElementPath();  // counts an array's element
        break;
      case Event::object_end:
      case Event::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool object;
    std::string path;
    std::set<std::string> keys;
    std::string key;  // the member being read
    size_t index;     // the next element of an array
  };

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  // The path of the value that starts now; advances the enclosing array.
  std::string ElementPath() {
    if (frames_.empty()) return "";
    Frame& parent = frames_.back();
    if (parent.object) return Join(parent.path, parent.key);
    return parent.path + "[" + std::to_string(parent.index++) + "]";
  }

  const std::string& file_;
  std::vector<Frame> frames_;
};

}  // namespace

nlohmann::json ParseJsonText(std::string_view text, const std::string& file) {
  // A UTF-8 byte-order mark is skipped by nlohmann's lexer: such files are accepted.
  StrictJson strict(file);
  const nlohmann::json::parser_callback_t callback = std::ref(strict);
  try {
    return nlohmann::json::parse(text, callback);
  } catch (const nlohmann::json::parse_error& e) {
    // Translate the byte offset into a line and column a person can find.
    const size_t offset = std::min<size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    size_t line = 1, column = 1;
    for (size_t i = 0; i < offset; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw InputError(file, "line " + std::to_string(line) + ", column " + std::to_string(column),
                     "expected valid JSON (" + std::string(e.what()) + ")");
  } catch (const nlohmann::json::out_of_range& e) {
    // A number literal too large for a double (1e400) is out_of_range.406, not a parse_error.
    throw InputError(
        file, "",
        "expected valid JSON with numbers a double can hold (" + std::string(e.what()) + ")");
  }
}

std::string Describe(const nlohmann::json& value) {
  std::string s = value.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

double CheckedNumber(const nlohmann::json& value, const std::string& file, const std::string& field,
                     double min, double max, const std::string& unit) {
  if (!value.is_number()) {
    throw InputError(
        file, field,
        "expected a number in " + FormatRange(min, max, unit) + ", got " + Describe(value));
  }
  const double x = value.get<double>();
  if (!std::isfinite(x) || x < min || x > max) {
    throw InputError(
        file, field,
        "expected a number in " + FormatRange(min, max, unit) + ", got " + Describe(value));
  }
  return x;
}

JsonObjectReader::JsonObjectReader(const nlohmann::json& value, std::string file, std::string path)
    : value_(value), file_(std::move(file)), path_(std::move(path)) {
  if (!value_.is_object()) {
    throw InputError(file_, path_.empty() ? std::string("top level") : path_,
                     "expected a JSON object, got " + Describe(value_));
  }
}

std::string JsonObjectReader::FieldPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void JsonObjectReader::Fail(const std::string& key, const std::string& expected) const {
  throw InputError(file_, FieldPath(key), expected);
}

bool JsonObjectReader::Has(const std::string& key) const { return value_.contains(key); }

const nlohmann::json& JsonObjectReader::Required(const std::string& key) {
  read_.insert(key);
  const auto it = value_.find(key);
  if (it == value_.end()) Fail(key, "is required but missing");
  if (it->is_null()) Fail(key, "is required, got null");
  return *it;
}

const nlohmann::json* JsonObjectReader::Optional(const std::string& key) {
  read_.insert(key);
  const auto it = value_.find(key);
  if (it == value_.end()) return nullptr;
  if (it->is_null()) Fail(key, "expected a value or no key at all, got null");
  return &*it;
}

double JsonObjectReader::Number(const std::string& key, double min, double max,
                                const std::string& unit) {
  return CheckedNumber(Required(key), file_, FieldPath(key), min, max, unit);
}

double JsonObjectReader::NumberOr(const std::string& key, double fallback, double min, double max,
                                  const std::string& unit) {
  const nlohmann::json* v = Optional(key);
  return v == nullptr ? fallback : CheckedNumber(*v, file_, FieldPath(key), min, max, unit);
}

long long JsonObjectReader::Integer(const std::string& key, long long min, long long max) {
  const nlohmann::json& v = Required(key);
  const std::string expected = "expected a whole number in [" + std::to_string(min) + ", " +
                               std::to_string(max) + "], got " + Describe(v);
  if (!v.is_number_integer()) Fail(key, expected);
  // nlohmann holds a non-negative literal unsigned: compare it as one, since above LLONG_MAX
  // it has no long long (and max + 1 would overflow).
  if (v.is_number_unsigned() &&
      (max < 0 || v.get<unsigned long long>() > static_cast<unsigned long long>(max))) {
    Fail(key, expected);
  }
  const long long x = v.get<long long>();
  if (x < min || x > max) Fail(key, expected);
  return x;
}

long long JsonObjectReader::IntegerOr(const std::string& key, long long fallback, long long min,
                                      long long max) {
  if (Optional(key) == nullptr) return fallback;  // refuses null as the other Or forms do
  return Integer(key, min, max);
}

std::string JsonObjectReader::String(const std::string& key) {
  const nlohmann::json& v = Required(key);
  if (!v.is_string()) Fail(key, "expected a string, got " + Describe(v));
  return v.get<std::string>();
}

std::string JsonObjectReader::StringOr(const std::string& key, const std::string& fallback) {
  const nlohmann::json* v = Optional(key);
  if (v == nullptr) return fallback;
  if (!v->is_string()) Fail(key, "expected a string, got " + Describe(*v));
  return v->get<std::string>();
}

std::string JsonObjectReader::Choice(const std::string& key,
                                     std::initializer_list<const char*> choices,
                                     const std::string& fallback) {
  const std::string s = StringOr(key, fallback);
  std::string list;
  for (const char* c : choices) {
    if (s == c) return s;
    list += (list.empty() ? "" : ", ") + std::string("\"") + c + "\"";
  }
  Fail(key, "expected one of " + list + ", got \"" + s + "\"");
}

void JsonObjectReader::Finish(std::initializer_list<const char*> also_known) {
  for (const char* k : also_known) read_.insert(k);
  for (const auto& [key, unused] : value_.items()) {
    if (read_.count(key) || (!key.empty() && key[0] == '$')) continue;
    std::string known;
    for (const std::string& k : read_) known += (known.empty() ? "" : ", ") + k;
    Fail(key, "unknown key; known keys here are: " + known);
  }
}

}  // namespace eodbench
