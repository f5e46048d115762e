#ifndef EODBENCH_BENCH_CATALOG_TUNING_BOX_H_
#define EODBENCH_BENCH_CATALOG_TUNING_BOX_H_

#include <string>
#include <vector>

#include "controllers/common/parameters.h"

namespace eodbench {

// One parameter that `eodbench tune` searches (one value shared by the three joints), in
// [lower, upper], on a log scale if `log`, starting from `start` (the provisional value before
// tuning), so that re-running the procedure reproduces the frozen default. Every field is
// required, `start` included: {"kp", 10.0, 5000.0, true} does not compile, rather than
// silently starting the search from 0.
struct TunedParameter {
  TunedParameter(std::string name_, double lower_, double upper_, bool log_, double start_)
      : name(std::move(name_)), lower(lower_), upper(upper_), log(log_), start(start_) {}
  std::string name;
  double lower;
  double upper;
  bool log;
  double start;
};

// What the common tuning procedure may change for one law (controllers/README.md,
// "Tuning"); the rest stays at its documented default. Empty: nothing to tune.
using TuningBox = std::vector<TunedParameter>;

// Throws std::invalid_argument, naming the parameter and its values, unless every entry names
// one parameter of `parameters` (once), has finite lower < upper within that parameter's
// [min, max], lower > 0 on a log scale, and a start in [lower, upper].
void ValidateTuningBox(const TuningBox& box, const ParameterList& parameters);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CATALOG_TUNING_BOX_H_
