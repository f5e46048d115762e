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
// kFailedObjective. p = (η, drag, backlash, deadband, R scale) within what physics allows (the
// effect table's physical ranges), and the latency d on a grid of whole samples. Every other
// plant key stays at the scenario's value.
//
// Method (FitObjective):
//   1. multistart: for every latency of the grid, a seeded Latin hypercube of `starts` points
//      over the 5-D box, every one of them polished by a seeded Nelder-Mead
//      (bench/tuning/nelder_mead.h) of `budget` evaluations, and the best `finalists` of them
//      polished further by `final_budget` more;
//   2. basins: the polished points within Δ of the best, merged when the straight path
//      between them never rises more than Δ above its higher end;
//   3. the best, rounded to the precision the scenario files carry (kFitDecimals) and scored
//      there: the fit;
//   4. profiles: each parameter on a grid over its range, every other parameter re-optimised
//      at each point (warm-started from the neighbouring point and from every basin), the
//      ends of {θ : J ≤ J_best + Δ} refined by bisection: the identified range;
//   5. the evidence set: the basins and the arms at the ends of each identified range.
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

#include "bench/identify/settling_readings.h"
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

// Δ: a point whose J is within Δ of the fit's is as good an explanation of the paper's numbers
// (bench/identify/README.md, "How close is close enough"). Basins, identified ranges and the
// evidence set use it.
inline constexpr double kEvidenceDelta = 0.05;

// The defaults of FitBounds: the physical ranges of the fitted effects (the effect table's),
// and every whole number of samples in the latency's.
std::array<FitBound, kFitDimensions> PhysicalFitBounds();
std::vector<int> PhysicalLatencyGrid();

// Where the fit searches.
struct FitBounds {
  std::array<FitBound, kFitDimensions> continuous = PhysicalFitBounds();
  std::vector<int> latency = PhysicalLatencyGrid();  // sensors.latency_samples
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

// J of any point: the simulation (FitRealArm), or a synthetic function (the tests).
using PointObjective = std::function<FitEvaluation(const FitPoint&)>;

// One parameter's profile. `objective` is the true profile: at each value, J minimised over
// every other parameter. `slice` is J with the others held at the fit, for comparison: a
// slice is not a profile.
struct Profile {
  std::string key;
  std::vector<double> values;     // ascending, the fit's value among them
  std::vector<double> objective;  // the profile, per value
  std::vector<FitPoint> argmin;   // where each profile value was found
  std::vector<double> slice_values;
  std::vector<double> slice;
  // {θ : profile(θ) <= threshold}: its hull, the ends interpolated between the last value
  // inside and the first outside (or the searched range's end when the profile stays inside).
  double identified_min = 0.0;
  double identified_max = 0.0;
  // "identified" (both ends inside the searched range), "bounded above only" / "bounded below
  // only" (one end on the searched range's), "not identified" (the identified range holds
  // the whole prior range), "flat: not identified" (J stays within Δ across the whole searched
  // range), "held fixed" (a range of one value).
  std::string verdict;
  std::string slice_verdict;  // the same reading applied to the slice
};

// A basin: a region of the parameters where J is within Δ of the best, with no barrier of more
// than Δ inside it.
struct Basin {
  FitPoint point;  // its best point
  FitEvaluation at;
  std::vector<int> latencies;  // the latencies of the polished starts that ended in it
  int starts = 0;              // how many polished starts ended in it
};

// An arm of the evidence set: a plant that explains the paper's numbers within Δ.
struct EvidenceArm {
  std::string label;  // "fit", "basin 2", "backlash_deg at its upper end", ...
  FitPoint point;
  double objective = 0.0;
};

struct FitOptions {
  int starts = 6;         // Latin-hypercube points per latency, every one polished
  int budget = 30;        // Nelder-Mead evaluations per start
  int finalists = 4;      // the best polished points, polished further
  int final_budget = 80;  // Nelder-Mead evaluations per finalist
  std::uint64_t seed = 1;
  int jobs = 0;             // worker threads (0: one per core); results do not depend on it
  int profile_points = 7;   // grid points per continuous parameter (the fit's value added)
  int profile_budget = 16;  // Nelder-Mead evaluations per profile point
  int refine = 2;           // bisections of each end of an identified range
  double delta = kEvidenceDelta;
  std::function<void(const std::string&)> progress;  // one line per stage (optional)
};

// The fit's six numbers with the settling time read another way (settling_readings.h): J
// under each reading, the RMSEs unchanged.
struct ReadingEvaluation {
  SettlingReading reading = SettlingReading::kStays;
  FitEvaluation at;  // settling: the duration if never settled under this reading
};

struct FitResult {
  FitNumbers target{};
  FitPoint start;  // kHandPickedProfile
  FitEvaluation at_start;
  FitPoint best;  // rounded to kFitDecimals
  FitEvaluation at_best;
  double best_unrounded = 0.0;  // J before rounding
  // J_best + Δ, J_best the lower of the fit's J and its J before rounding: the band that
  // basins, identified ranges and the evidence set are read against.
  double threshold = 0.0;
  std::vector<Basin> basins;                // best first
  std::vector<double> best_per_latency;     // the latency profile, per grid latency
  std::vector<Profile> profiles;            // kFitEffects order, then latency_samples
  std::vector<EvidenceArm> evidence;        // the fit first
  std::vector<ReadingEvaluation> readings;  // at the fit (FitRealArm only)
  std::vector<SettlingCapCell> caps;        // the paper's exp1 cells against the slew cap
  int polished = 0;                         // starts polished
  int evaluations = 0;                      // simulations spent, profiles included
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

// The same method on any objective (thread-safe: it is called from several threads). `start`
// is the "before" point reported beside the fit.
FitResult FitObjective(const PointObjective& objective, const FitNumbers& target,
                       const FitBounds& bounds, const FitOptions& options,
                       const FitPoint& start = kHandPickedProfile);

// J at one point under each settling reading (one simulation).
std::vector<ReadingEvaluation> EvaluateReadings(const std::filesystem::path& scenario_file,
                                                const FitNumbers& target, const FitPoint& point);

// J for one point (one simulation), for tests and the reports.
FitEvaluation EvaluatePoint(const std::filesystem::path& scenario_file, const FitNumbers& target,
                            const FitPoint& point);

// The verdict of a profile (or a slice) given its identified range, the searched range and the
// prior range (see Profile::verdict).
std::string RangeVerdict(double identified_min, double identified_max, const FitBound& searched,
                         const EffectRange& prior, bool flat);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IDENTIFY_IDENTIFY_H_
