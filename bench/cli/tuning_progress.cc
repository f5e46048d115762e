#include "bench/cli/tuning_progress.h"

#include <iostream>
#include <mutex>

#include "bench/io/format.h"

namespace eodbench {
namespace {

std::string JText(double j) {
  return j >= kDivergedObjective ? std::string("diverged") : FormatSignificant(j, 6);
}

}  // namespace

std::function<void(const TuningProgress&)> TuningProgressLines(std::string label) {
  double last_printed = 0.0;  // seconds of the search at the last line
  return [label = std::move(label), last_printed](const TuningProgress& p) mutable {
    const bool due = p.evaluation == 1 || p.evaluation == p.budget ||
                     p.seconds - last_printed >= kProgressSeconds;
    if (!due) return;
    last_printed = p.seconds;
    const std::string line = label + ": evaluation " + std::to_string(p.evaluation) + " of " +
                             std::to_string(p.budget) + ", best J " + JText(p.best) +
                             " (this one " + JText(p.objective) + "), " +
                             FormatFixed(p.seconds, 1) + " s\n";
    static std::mutex mutex;  // whole lines from the protocol's threads
    const std::lock_guard<std::mutex> lock(mutex);
    std::cerr << line << std::flush;
  };
}

}  // namespace eodbench
