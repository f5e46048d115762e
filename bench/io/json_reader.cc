#include "bench/io/json_reader.h"

#include <cmath>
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

using Json = nlohmann::json;

// Builds the DOM from nlohmann's SAX events, in one pass, and refuses what nlohmann would
// accept silently: nesting deeper than kMaxJsonDepth, and a key given twice in one object
// (nlohmann keeps the last one, so a forgotten earlier value would be ignored without a word).
// Not the DOM parser's callback: that one rescans the parent container at the end of every
// object and array, so a long array of objects took quadratic time (30 s for 1 MB of {}).
// The dotted path of where it is ("a.b[2].c") is made only for a message.
class StrictJson {
 public:
  explicit StrictJson(const std::string& file) : file_(file) {}

  Json Take() { return std::move(root_); }

  bool null() { return Value(nullptr); }
  bool boolean(bool value) { return Value(value); }
  bool number_integer(Json::number_integer_t value) { return Value(value); }
  bool number_unsigned(Json::number_unsigned_t value) { return Value(value); }
  bool number_float(Json::number_float_t value, const Json::string_t&) { return Value(value); }
  bool string(Json::string_t& value) { return Value(std::move(value)); }
  bool binary(Json::binary_t& value) { return Value(Json::binary(std::move(value))); }

  bool start_object(std::size_t) { return Open(Json::value_t::object); }
  bool start_array(std::size_t) { return Open(Json::value_t::array); }
  bool end_object() { return Close(); }
  bool end_array() { return Close(); }

  bool key(Json::string_t& key) {
    CheckDepth();
    Frame& object = frames_.back();
    auto [it, inserted] = object.value->get_ref<Json::object_t&>().try_emplace(key, nullptr);
    if (!inserted) {
      throw InputError(file_, Join(PathOfInnermost(), key),
                       "appears twice in one object; expected each key once");
    }
    object.key = &it->first;
    member_ = &it->second;
    return true;
  }

  // Syntax errors and numbers too large for a double: thrown as nlohmann made them, with
  // their type (parse_error, out_of_range), for ParseJsonText to translate.
  template <class Exception>
  bool parse_error(std::size_t, const std::string&, const Exception& error) {
    throw error;
  }

 private:
  struct Frame {
    Json* value;                       // the object or array being filled
    const std::string* key = nullptr;  // an object's member being read
  };

  // The value that starts now: not nested in kMaxJsonDepth containers or more.
  void CheckDepth() const {
    if (frames_.size() >= static_cast<size_t>(kMaxJsonDepth)) {
      throw InputError(
          file_, "",
          "expected JSON nested at most " + std::to_string(kMaxJsonDepth) + " levels deep");
    }
  }

  // Puts `value` where the next value goes: the top level, the array's end or the member
  // whose key was just read. Returns where it now is.
  Json* Place(Json&& value) {
    CheckDepth();
    if (frames_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Json& parent = *frames_.back().value;
    if (parent.is_array()) {
      auto& array = parent.get_ref<Json::array_t&>();
      array.push_back(std::move(value));
      return &array.back();
    }
    *member_ = std::move(value);
    return member_;
  }

  bool Value(Json&& value) {
    Place(std::move(value));
    return true;
  }
  bool Open(Json::value_t type) {
    // The parent's storage does not move while this child is filled: nothing else is added
    // to the parent until it ends.
    frames_.push_back({Place(Json(type))});
    return true;
  }
  bool Close() {
    frames_.pop_back();
    return true;
  }

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  // The dotted path of the innermost container, e.g. "a.b[2]".
  std::string PathOfInnermost() const {
    std::string path;
    for (size_t i = 0; i + 1 < frames_.size(); ++i) {
      const Frame& frame = frames_[i];
      path = frame.value->is_array() ? path + "[" + std::to_string(frame.value->size() - 1) + "]"
                                     : Join(path, *frame.key);
    }
    return path;
  }

  const std::string& file_;
  Json root_;
  std::vector<Frame> frames_;
  Json* member_ = nullptr;
};

}  // namespace

nlohmann::json ParseJsonText(std::string_view text, const std::string& file) {
  // A UTF-8 byte-order mark is skipped by nlohmann's lexer: such files are accepted.
  StrictJson strict(file);
  try {
    nlohmann::json::sax_parse(text, &strict);
    return strict.Take();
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
