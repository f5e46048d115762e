#ifndef EODBENCH_BENCH_IO_JSON_READER_H_
#define EODBENCH_BENCH_IO_JSON_READER_H_

#include <filesystem>
#include <initializer_list>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace eodbench {

// Deeper nesting is refused: nlohmann copies, compares and prints values recursively, so a
// file of 100000 '[' would overflow the stack. Our files nest at most 11 deep.
inline constexpr int kMaxJsonDepth = 100;

// Parses a JSON file (read with ReadTextFile: a regular file of at most kMaxInputBytes);
// InputError naming the file, and the line and column of a syntax error or the field, for a
// syntax error, a number too large for a double, nesting deeper than kMaxJsonDepth, or a key
// that appears twice in one object (nlohmann would keep the last one silently). A UTF-8
// byte-order mark at the start is accepted.
nlohmann::json ReadJsonFile(const std::filesystem::path& path);
// The same for `text`, the contents of `file` (named in messages).
nlohmann::json ParseJsonText(std::string_view text, const std::string& file);

// Reads the fields of one JSON object with range checks, and remembers which keys were read
// so that Finish() can reject unknown ones (a typo in a key is an error, not a silent
// default). Every error is an InputError naming the file, the dotted field path and what was
// expected, e.g. "exp2.json: sensors.velocity_cutoff_hz: expected a number in (0, 50] Hz, got -3".
class JsonObjectReader {
 public:
  JsonObjectReader(const nlohmann::json& value, std::string file, std::string path);

  bool Has(const std::string& key) const;
  const nlohmann::json& Required(const std::string& key);
  const nlohmann::json* Optional(const std::string& key);

  // A finite number in [min, max] (the unit only decorates messages).
  double Number(const std::string& key, double min, double max, const std::string& unit);
  double NumberOr(const std::string& key, double fallback, double min, double max,
                  const std::string& unit);
  long long Integer(const std::string& key, long long min, long long max);
  long long IntegerOr(const std::string& key, long long fallback, long long min, long long max);
  std::string String(const std::string& key);
  std::string StringOr(const std::string& key, const std::string& fallback);
  // One of `choices`.
  std::string Choice(const std::string& key, std::initializer_list<const char*> choices,
                     const std::string& fallback);

  // Throws if any key was never read, listing the known ones. Keys starting with '$' (such
  // as "$schema") are always allowed.
  void Finish(std::initializer_list<const char*> also_known = {});

  std::string FieldPath(const std::string& key) const;
  const std::string& file() const { return file_; }
  [[noreturn]] void Fail(const std::string& key, const std::string& expected) const;

 private:
  const nlohmann::json& value_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

// Checks that `value` is a finite number in [min, max]; else InputError(file, field, ...).
double CheckedNumber(const nlohmann::json& value, const std::string& file, const std::string& field,
                     double min, double max, const std::string& unit);

// A short rendering of a JSON value for messages (long values are cut).
std::string Describe(const nlohmann::json& value);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IO_JSON_READER_H_
