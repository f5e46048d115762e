#ifndef EODBENCH_BENCH_IO_DEMAND_H_
#define EODBENCH_BENCH_IO_DEMAND_H_

#include <string_view>

// EODBENCH_DEMAND(condition, message): an internal invariant, checked in every build. If
// `condition` is false, prints one line on stderr naming the file and line, the condition and
// `message` (a std::string_view or anything that converts to one, evaluated only then), and
// aborts. For what a caller inside eodbench guarantees, never for user input: a bad file, flag
// or parameter is an InputError or a ParameterError (bench/io/input_error.h), which the CLI
// reports with exit code 2; a failed demand is a bug.
//
//   EODBENCH_DEMAND(trace.HasEveryColumn(), "TraceCsv needs a TraceDetail::kFull trace");
#define EODBENCH_DEMAND(condition, message)                                         \
  do {                                                                              \
    if (!(condition)) {                                                             \
      ::eodbench::demand_internal::Fail(__FILE__, __LINE__, #condition, (message)); \
    }                                                                               \
  } while (false)

namespace eodbench::demand_internal {

// "eodbench: internal error (a bug): bench/x/y.cc:12: 'condition' failed: message", then abort.
[[noreturn]] void Fail(const char* file, int line, const char* condition, std::string_view message);

}  // namespace eodbench::demand_internal

#endif  // EODBENCH_BENCH_IO_DEMAND_H_
