#ifndef EODBENCH_BENCH_CLI_TUNING_PROGRESS_H_
#define EODBENCH_BENCH_CLI_TUNING_PROGRESS_H_

// The progress lines of a running search (tune, protocol) on stderr, never on stdout, whose JSON
// or summary stays as it was:
//   tune: pid on exp1: evaluation 13 of 30, best J 19.9397 (this one 24.5233), 3.5 s
// one for the first evaluation, then at most one every kProgressSeconds, and one for the last.

#include <functional>
#include <string>

#include "bench/tuning/tuner.h"

namespace eodbench {

inline constexpr double kProgressSeconds = 1.0;

// A TuningOptions::progress that prints `label` (e.g. "tune: pid on exp1") and the progress as
// above. Several of them may print at once from their threads: each line is written whole.
std::function<void(const TuningProgress&)> TuningProgressLines(std::string label);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CLI_TUNING_PROGRESS_H_
