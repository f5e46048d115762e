#ifndef EODBENCH_BENCH_IDENTIFY_IDENTIFY_H_
#define EODBENCH_BENCH_IDENTIFY_IDENTIFY_H_

// Identification of the real-arm profile against the paper (bench/identify/README.md).
//
// The paper fully specifies one controller, ABFTSMC (its Table 3 gains), so ABFTSMC on the
// real-arm exp1 is the instrument: the plant's unknown effects are fitted so that its six
// numbers of Tables 4-5 (settling time and rmse_10s per joint) match the paper's.
//
//   J(p) = Σ_{j=1..3} log²(T_j(p) / T_j^paper) + Σ_{j=1..3} log²(R_j(p) / R_j^paper)
//
// with T_j the settling time (bench/metrics/metrics.h; a joint that never settles scores the
// run's duration) and R_j the RMSE over the paper's 10 s window. A diverged run scores
// kFailedObjective. p = (η, drag, backlash, deadband, R scale) in their plausible ranges, and
// the latency d on a grid of whole samples. Every other plant key stays at the scenario's
// value.
//
// Method: for every latency of the grid, a seeded Latin hypercube of `starts` points over
// the 5-D box, then a seeded Nelder-Mead (bench/tuning/nelder_mead.h, with restarts) of
// `budget` evaluations from the best of them; the best over the grid wins. The fit is then
// rounded to the precision the scenario files carry (kFitDecimals) and re-evaluated there.
// Every evaluation is a pure function of its point; jobs store results by index, so the
// outcome is the same for any thread count.

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/plant/effect_table.h"
#include "controllers/common/types.h"

namespace eodbench {

// The continuous parameters, in this order everywhere, and the latency, searched on a grid of
// whole samples. Their keys, units, legal and prior ranges are the effect table's
// (bench/plant/effect_table.h).
inline constexpr int kFitDimensions = 5;
inline constexpr std::array<Effect, kFitDimensions> kFitEffects = {
    Effect::kWormEfficiency, Effect::kDragNm, Effect::kBacklashDeg, Effect::kDeadbandV,
    Effect::kResistanceScale};
inline constexpr Effect kFitLatency = Effect::kLatencySamples;
// Decimals the fitted values are rounded to (and written with).
inline constexpr std::array<int, kFitDimensions> kFitDecimals = {3, 2, 3, 3, 3};
inline constexpr double kFailedObjective = 100.0;  // a diverged run

// One bounded parameter: lower == upper holds it fixed.
struct FitBound {
  double lower = 0.0;
  double upper = 0.0;
};

// A point of the search.
struct FitPoint {
  std::array<double, kFitDimensions> x{};
  int latency = 0;  // samples
};

// The mid-range values the real-arm scenarios had before identification (scenarios/README.md),
// the "before" of the reports: a constant, so that the reports do not depend on whether the
// scenario files already hold the fit.
inline constexpr FitPoint kHandPickedProfile = {{0.4, 20.0, 1.0, 1.0, 1.2}, 2};

// The defaults of FitBounds: the prior ranges of the fitted effects, and every whole number
// of samples in the latency's.
std::array<FitBound, kFitDimensions> PriorFitBounds();
std::vector<int> PriorLatencyGrid();

// Where the fit searches.
struct FitBounds {
  std::array<FitBound, kFitDimensions> continuous = PriorFitBounds();
  std::vector<int> latency = PriorLatencyGrid();  // sensors.latency_samples
};

// Reads a bounds file: {"worm_efficiency": [lo, hi], ..., "latency_samples": [d, ...]}, every
// key optional (absent: the default). InputError naming the file, the key and the legal range
// (the scenario keys' legal ranges, scenarios/README.md) for anything else.
FitBounds ReadFitBounds(const std::filesystem::path& path);
FitBounds ParseFitBounds(const nlohmann::json& json, const std::string& file);

// The six fitted numbers, in the objective's order: settling q1..q3 (s), rmse_10s q1..q3 (deg).
using FitNumbers = std::array<double, 6>;

struct FitEvaluation {
  bool ok = false;  // false: the run diverged
  double objective = kFailedObjective;
  FitNumbers ours{};                    // settling: the duration if never settled
  std::array<bool, kJoints> settled{};  // whether joint j settled at all
  FitNumbers log_ratio{};               // log(ours / paper)
};

// One parameter's profile: the objective along its range, the others held at the fit.
struct Profile {
  std::string key;
  std::vector<double> values;
  std::vector<double> objective;
  std::string verdict;  // "identified", "bounded on one side", "at its lower bound", ..., "flat"
};

struct FitOptions {
  int starts = 16;  // Latin-hypercube points per latency
  int budget = 80;  // Nelder-Mead evaluations per latency
  std::uint64_t seed = 1;
  int jobs = 0;            // worker threads (0: one per core); results do not depend on it
  int profile_points = 9;  // per continuous parameter
  std::function<void(const std::string&)> progress;  // one line per stage (optional)
};

struct FitResult {
  FitNumbers target{};
  FitPoint start;  // kHandPickedProfile
  FitEvaluation at_start;
  FitPoint best;  // rounded to kFitDecimals
  FitEvaluation at_best;
  std::vector<double> best_per_latency;  // objective of each grid latency's search
  int evaluations = 0;                   // simulations spent, profiles included
  std::vector<Profile> profiles;         // kFitEffects order, then latency_samples
};

// The fit's target from the paper's exp1 ABFTSMC row. InputError naming `file` if a number
// is missing or not positive.
FitNumbers PaperTarget(const std::filesystem::path& paper_file);

// Writes the point's values into a scenario document (`Json`: nlohmann's json or ordered_json)
// at their keys (plant.<key>, sensors.latency_samples): what --write-scenarios writes.
template <class Json>
void WritePoint(Json& document, const FitPoint& point) {
  auto put = [&document](Effect effect, const Json& value) {
    const EffectEntry& e = EffectInfo(effect);
    document[std::string(EffectSectionKey(e.section))][std::string(e.key)] = value;
  };
  for (int k = 0; k < kFitDimensions; ++k) put(kFitEffects[k], point.x[k]);
  put(kFitLatency, point.latency);
}
// `document` with the point's values written in.
nlohmann::json WithPoint(nlohmann::json document, const FitPoint& point);

// The point's values written into a scenario's effects (SetEffect).
void SetPoint(const FitPoint& point, PlantEffects& plant, SensorConfig& sensors);

// The fit on the scenario `scenario_file` (the real-arm exp1). ABFTSMC runs with its
// defaults (Table 3): any "controllers" override in the file is ignored.
FitResult FitRealArm(const std::filesystem::path& scenario_file, const FitNumbers& target,
                     const FitBounds& bounds, const FitOptions& options);

// J for one point (one simulation), for tests and the profiles.
FitEvaluation EvaluatePoint(const std::filesystem::path& scenario_file, const FitNumbers& target,
                            const FitPoint& point);

// The verdict of a profile whose minimum is at `best`: a side counts as rising if J climbs
// there by at least max(kProfileRise, kProfileRelativeRise * J at the fit) — the relative
// part keeps the simulator's jitter in a large J from passing for information.
inline constexpr double kProfileRise = 0.05;
inline constexpr double kProfileRelativeRise = 0.05;
std::string ProfileVerdict(const Profile& profile, double best_value, double best_objective);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IDENTIFY_IDENTIFY_H_
