#ifndef EODBENCH_BENCH_IDENTIFY_BASELINES_H_
#define EODBENCH_BENCH_IDENTIFY_BASELINES_H_

// The paper's baselines, explained (bench/identify/README.md, "The paper's baselines").
//
// The paper publishes no gains for PID and RCSMC, and its rows for them are far worse than a
// fairly tuned PID or RCSMC on the identified arm. So the question turns around: which gains
// make the law, on the fitted exp1, reproduce the paper's own Table 4-5 row for it? The
// objective is identify's J (identify.h) with the law's row as its target:
//
//   J(g) = Σ_{j=1..3} log²(T_j(g) / T_j^paper) + Σ_{j=1..3} log²(R_j(g) / R_j^paper)
//
// T_j the settling time (the run's duration if joint j never settles), R_j rmse_10s; a run
// that diverges, or gains the law refuses, score kFailedObjective.
//
// g = the parameters of the law's tuning box (LawEntry::tuning), searched in the widened box of
// WidenedBox (the paper's gains lie outside the fair box), by default one value per joint: the
// paper's rows ask for very different behaviour from joint to joint (its PID's q2 settles in
// 16 s, q1 and q3 in 2 s or less), which one set of gains for all three cannot give. With
// `per_joint = false`, one value shared by the three joints, as the common tuning procedure
// has. Every other parameter keeps the law's default; the scenario's own "controllers"
// overrides are ignored, so the result does not depend on what the file holds.
//
// Method: a seeded Latin hypercube of `starts` points over the box (log scale), every one
// simulated; then `polished` seeded Nelder-Mead searches (bench/tuning/nelder_mead.h) of
// `budget` simulations each:
//  - shared gains: search r starts from the r-th best point of the hypercube; the result is
//    the best point seen;
//  - per joint: the six numbers split into three pairs (T_j, R_j), and joint j's pair depends
//    on joint j's gains alone up to the weak coupling through the arm (the worm gears make it
//    very weak), so J = Σ_j J_j(g_j), J_j = log²(T_j / T_j^paper) + log²(R_j / R_j^paper).
//    Search r starts each joint from the hypercube point with the r-th best J_j, and is three
//    Nelder-Mead searches in lock step, one per joint over its own gains, sharing every
//    simulation: simulation k runs each joint at its own search's k-th point and hands each
//    search its joint's J_j. Two candidates: each joint's best gains over all searches and the
//    hypercube, put together, and the simulated point of lowest J (in case the coupling makes
//    that one better).
// The candidates are rounded to kBaselineDigits significant digits (the precision of the
// parameter files) and simulated once more there; the lowest J wins, so the J reported is the
// whole run's, at exactly the gains returned. Every evaluation is a pure function of its point
// and is stored by its index (RunJobs), so the outcome is the same for any thread count.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/catalog/law_entry.h"
#include "bench/identify/identify.h"
#include "bench/report/paper.h"
#include "bench/runner/prepared_scenario.h"

namespace eodbench {

// Each bound of the fair box is divided (lower) or multiplied (upper) by this, then kept within
// the parameter's legal range (its parameter table).
inline constexpr double kBaselineWidening = 30.0;
// Significant digits of the fitted gains (as evaluated and written).
inline constexpr int kBaselineDigits = 4;

// The defaults spend at most 32 + 4 x 60 + 2 = 274 simulations per law.
struct BaselineOptions {
  bool per_joint = true;  // one value per joint and parameter; false: one for all three
  int starts = 32;        // Latin-hypercube points, each simulated once
  int polished = 4;       // Nelder-Mead searches (at most `starts`), one job each
  int budget = 60;        // simulations per search
  double widening = kBaselineWidening;
  std::uint64_t seed = 1;
  int jobs = 0;  // worker threads (0: one per core); results do not depend on it
  std::function<void(const std::string&)> progress;  // one line per stage (optional)
};

struct BaselineFit {
  std::string law;
  FitNumbers target{};  // the paper's row: settling q1..q3 (s), rmse_10s q1..q3 (deg)
  TuningBox box;        // as searched (WidenedBox); `start` is unused
  bool per_joint = true;
  // {"kp": [q1, q2, q3], ...} (per joint) or {"kp": ..., ...}: the --params form
  nlohmann::json gains = nlohmann::json::object();
  FitEvaluation at_best;  // J and the six numbers at `gains` (as rounded)
  // J reached by each search, best first (per joint: Σ_j of its searches' best J_j)
  std::vector<double> polished_objective;
  int evaluations = 0;  // simulations spent
};

// The law's exp1 row of the paper's Tables 4-5, in FitNumbers order. InputError naming `file`
// and the field if the paper has no exp1, no row for `law`, or a number missing or not
// positive (a dash cannot be fitted on).
FitNumbers PaperRowTarget(const PaperTables& paper, const std::string& law,
                          const std::string& file);

// The law's tuning box widened by `widening` (>= 1): a parameter with lower > 0 becomes
// [max(lower / w, min), min(upper * w, max)] on a log scale; one with lower <= 0 keeps its
// centre and has its width multiplied by w, linearly, within [min, max]. [min, max] is the
// parameter's legal range. InputError naming the law if its box is empty.
TuningBox WidenedBox(const LawEntry& entry, double widening);

// J of the law with `gains` (the --params form, over its defaults) on `exp1`: one simulation.
FitEvaluation EvaluateBaseline(const PreparedScenario& exp1, const LawEntry& entry,
                               const nlohmann::json& gains, const FitNumbers& target);

// The fit on a prepared exp1 (the fitted real-arm exp1), for the law called `law`. InputError
// if it is not in the catalog, has nothing to tune, or (per joint) a parameter of its box takes
// one value for all joints. Thread-safe: `exp1` is only read.
BaselineFit FitPaperBaseline(const PreparedScenario& exp1, const std::string& law,
                             const FitNumbers& target, const BaselineOptions& options);
// The same on a scenario document (`file` names it and resolves its relative paths).
BaselineFit FitPaperBaseline(const nlohmann::json& document, const std::filesystem::path& file,
                             const std::string& law, const FitNumbers& target,
                             const BaselineOptions& options);

// gains[k] / reference[k] for every key of `gains` that `reference` also has (e.g. the
// paper-like gains against the fairly tuned ones), per joint (three ratios) if either is an
// array of three, else one.
std::map<std::string, std::vector<double>> GainRatios(const nlohmann::json& gains,
                                                      const nlohmann::json& reference);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IDENTIFY_BASELINES_H_
