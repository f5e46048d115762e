#ifndef EODBENCH_BENCH_SENSITIVITY_STUDY_H_
#define EODBENCH_BENCH_SENSITIVITY_STUDY_H_

#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench/report/claims.h"
#include "bench/report/tables.h"
#include "bench/sensitivity/effects.h"

namespace eodbench {

// The one-at-a-time sensitivity study (bench/sensitivity/README.md): every scenario with every
// effect stripped (the baseline), then with one effect alone at each end of its range, run
// with every controller; what moves, who is best, and how far apart the controllers are.

struct StudyScenario {
  std::filesystem::path path;
  SectionKind kind = SectionKind::kPaper;  // which headline metrics it is judged on
};

// One effect and its two levels (by default the ends of its prior range).
struct EffectLevels {
  Effect effect = Effect::kWormEfficiency;
  double low = 0.0;
  double high = 0.0;
};
// `effect` at the ends of its prior range.
EffectLevels PriorLevels(Effect effect);

struct StudyOptions {
  std::vector<StudyScenario> scenarios;  // in report order
  std::vector<std::string> controllers;  // catalog names, in report order
  std::vector<EffectLevels> effects;     // in report order
  int jobs = 1;                          // worker threads; results do not depend on it
  // A --params file per controller (as `eodbench run --params` reads), applied in every scenario
  // on every plant after the scenario's own gains; each name one of `controllers`.
  std::map<std::string, std::filesystem::path> params{};
};

// The headline metrics are metrics of the table (bench/metrics/metric_table.h), each the mean
// over the three joints, lower is better. A joint without a value (never settled, no steady
// window) makes the headline empty (infinity): worse than any number.
//
// The metrics a scenario of `kind` is judged on: rmse_10s (the paper's 10 s window) and
// settling_time for the paper's experiments, steady_rmse and limit_cycle for the precision
// suite.
std::vector<Metric> HeadlineMetrics(SectionKind kind);

// The mean over the joints of `metric` (infinity if a joint has none or the run diverged).
double Headline(const RunScore& score, Metric metric);
// One joint's value of `metric` (infinity if none).
double JointValue(const JointMetrics& joint, Metric metric);

// Two controllers are ordered only when one's value is below the other's by more than this
// fraction and by more than the metric's floor: closer than that is a tie, not a ranking.
inline constexpr double kRankTolerance = 0.01;
// Below the floor a difference is not one a user could see: 0.01 deg is a ninth of one count of
// the arm's 12-bit encoder (0.088 deg), 0.01 s is one control period.
inline constexpr double kAngleFloorDeg = 0.01;
inline constexpr double kTimeFloorS = 0.01;
double MetricFloor(Metric metric);

// a is clearly better than b: a (1 + kRankTolerance) < b and b - a > floor (a finite value
// beats infinity).
bool ClearlyBetter(double a, double b, double floor);

// A plant of the study: the baseline (effect = -1) or one effect at one level.
struct StudyPlant {
  int effect = -1;     // index into StudyOptions::effects; -1: baseline
  bool high = false;   // which end
  double value = 0.0;  // the level
};

struct Study {
  std::vector<std::string> scenarios;  // names, in report order
  std::vector<SectionKind> kinds;      // per scenario
  std::vector<std::string> controllers;
  std::vector<ParamsSource> params;  // per controller: "scenario", or "--params" and its file
  std::vector<EffectLevels> effects;
  std::vector<StudyPlant> plants;     // plants[0] is the baseline, then low, high per effect
  std::vector<RunScore> runs;         // runs[(p * scenarios + s) * controllers + c]
  std::vector<std::string> failures;  // "scenario/controller/plant: at t = ... s: reason"
  int jobs = 1;                       // not reproducible: for the command's summary only
  double physics_steps = 0.0;
  double wall_seconds = 0.0;

  const RunScore& Run(size_t plant, size_t scenario, size_t controller) const {
    return runs[(plant * scenarios.size() + scenario) * controllers.size() + controller];
  }
  size_t PlantOf(size_t effect, bool high) const { return 1 + 2 * effect + (high ? 1 : 0); }
};

// The ranking of the controllers on one scenario, one metric, one plant.
struct Ranking {
  std::vector<double> values;  // per controller (infinity: none)
  std::vector<size_t> order;   // controllers, best first (ties by report order)
  std::vector<size_t> best;    // every controller not clearly worse than the first
  // max(worst, floor) / max(best, floor); infinity if a value is none
  double spread = 0.0;
  double floor = 0.0;  // MetricFloor of the metric ranked
};

Ranking RankControllers(const Study& study, size_t plant, size_t scenario, Metric metric);

// A pair whose order reversed against the baseline: `better` was clearly behind `worse` on the
// baseline and is clearly ahead under the effect.
struct Flip {
  size_t better = 0;  // controller
  size_t worse = 0;
};
std::vector<Flip> Flips(const Ranking& baseline, const Ranking& effect);

// Reads, strips and varies every scenario, checks every controller (with its --params file) on
// every plant, then runs them all on options.jobs threads. InputError for a bad scenario,
// controller, parameter file or level before anything runs; a run that diverges is recorded
// (RunScore::ok false) and listed in failures.
Study RunStudy(const StudyOptions& options);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_SENSITIVITY_STUDY_H_
