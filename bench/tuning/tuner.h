#ifndef EODBENCH_BENCH_TUNING_TUNER_H_
#define EODBENCH_BENCH_TUNING_TUNER_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bench/catalog/control_laws.h"
#include "bench/runner/experiment.h"

namespace eodbench {

// The one tuning procedure every controller goes through (controllers/README.md, "Tuning"):
// a seeded Nelder-Mead search over a box, with the same evaluation budget for each
// controller, minimizing on one scenario (exp1)
//   J = sum_j IAE_j [deg s] + w_chat * sum_j chattering_j [V/s]        (w_chat = 0.02 deg s^2/V)
// A run that diverges scores kDivergedObjective. Each tuned parameter is one number shared
// by the three joints (every controller gets the same kind of freedom).
// How far a search has got, after each of its `budget` evaluations (TuningOptions::progress).
struct TuningProgress {
  int evaluation = 0;    // 1-based
  int budget = 0;        // TuningOptions::budget
  double objective = 0;  // J of this evaluation (kDivergedObjective: diverged)
  double best = 0;       // the lowest J so far, the start's included
  double seconds = 0.0;  // wall time since the search began
};

struct TuningOptions {
  int budget = 150;  // simulations per controller
  std::uint64_t seed = 1;
  double chattering_weight = 0.02;  // deg s per (V/s)
  std::optional<TuningBox> box;     // searched instead of the entry's own (tune --box, --bound,
                                    // --start); validated by the caller
  // Called after every evaluation of the search, from the thread that runs Tune (several
  // searches at once call theirs at once); optional, e.g. for `eodbench tune` to print progress.
  // It changes nothing of the result.
  std::function<void(const TuningProgress&)> progress;
};

inline constexpr double kDivergedObjective = 1e9;

struct TuningResult {
  ParameterList parameters;      // the starting parameters with the tuned values in place
  double default_objective = 0;  // J at the starting parameters (the frozen defaults, or
                                 // whatever the scenario and --params make of them)
  double start_objective = 0;    // J at the box's start values (where the search begins)
  double best_objective = 0;
  int evaluations = 0;
  int restarts = 0;
  std::vector<double> best_iae;         // per joint, deg s, at the best point
  std::vector<double> best_chattering;  // per joint, V/s
};

// J for a finished run.
double TuningObjective(const RunResult& result, const std::vector<JointMetrics>& metrics,
                       double chattering_weight);

// A tuned value this close to a bound of its box draws a warning: within this fraction of the
// box's range, measured on the box's own scale (for a log-scaled box, of log(upper) - log(lower),
// the scale the search moves on: 1.07 in a linear [1, 5] is 1.75 % of the range from its lower
// bound and is warned about; in a log-scaled [1, 5] it is 4.2 % and is not, while in a log-scaled
// [1, 100] it is 1.5 % and is).
inline constexpr double kNearBoundFraction = 0.02;

// What `eodbench tune` warns about in a result, one line each (empty: nothing): a tuned value
// on or near a bound of its box (kNearBoundFraction: the optimum may lie outside it), and a
// result whose J is worse than the defaults' (the search never reached them from its start).
std::vector<std::string> TuningWarnings(const TuningResult& result, const TuningBox& box);

// Searches the tuning box of `start`'s law (or options.box) from its start values. The other
// parameters are `start`'s, the plan `eodbench run` would use on this scenario (MakeRunPlan:
// the defaults, the scenario's gains, --params). InputError if the law has nothing to tune or
// its box names a parameter it does not have.
TuningResult Tune(const PreparedScenario& scenario, const RunPlan& start,
                  const TuningOptions& options);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_TUNING_TUNER_H_
