#ifndef EODBENCH_BENCH_IO_INPUT_ERROR_H_
#define EODBENCH_BENCH_IO_INPUT_ERROR_H_

#include <exception>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace eodbench {

// Bad input from a user: a file that is missing or malformed, a field out of range, an
// unknown name. The CLI prints what() on one line and exits with code 2, having written
// nothing. The message always names the file, the field and what was expected:
//   "scenarios/exp2.json: control_period: expected a whole multiple of timestep (0.001 s), got
//   0.0015"
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& field, const std::string& expected)
      : std::runtime_error(Compose(file, field, expected)) {}

 private:
  static std::string Compose(const std::string& file, const std::string& field,
                             const std::string& expected) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (!field.empty()) s += ": " + field;
    return s + ": " + expected;
  }
};

// An output the command could not write: a folder that cannot be created, a full disk, a
// closed or full stdout. Exit code 2 like bad input, one line naming the file (or "stdout")
// and the flag; the outputs that were not yet in place are left as they were (output_set.h).
class OutputError : public InputError {
 public:
  using InputError::InputError;
};

// Where a translated error is reported (Translate): InputError(file, field, prefix + what()).
struct InputWhere {
  std::string file;
  std::string field;
  std::string prefix;  // before the error's what(), e.g. "backlash: "; may be empty
};

// Runs `fn` and returns what it returns. An exception of one of `Errors` (each a std::exception)
// from it becomes InputError(where.file, where.field, where.prefix + what()); any other passes
// through unchanged, so that a bug stays a bug. The one way to put a user's file and field on
// an error that code below knew nothing of:
//   const Backlash b = Translate<std::invalid_argument>({file, "", "backlash: "}, [&] {
//     return ParseBacklash(text);
//   });
template <typename... Errors, typename Fn>
decltype(auto) Translate(const InputWhere& where, Fn&& fn) {
  static_assert(sizeof...(Errors) > 0, "Translate<Errors...>: name the errors it translates");
  static_assert((std::is_base_of_v<std::exception, Errors> && ...),
                "Translate<Errors...>: each error is a std::exception");
  try {
    return std::forward<Fn>(fn)();
  } catch (const std::exception& e) {
    if ((... || (dynamic_cast<const Errors*>(&e) != nullptr))) {
      throw InputError(where.file, where.field, where.prefix + e.what());
    }
    throw;
  }
}

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IO_INPUT_ERROR_H_
