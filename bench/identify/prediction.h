#ifndef EODBENCH_BENCH_IDENTIFY_PREDICTION_H_
#define EODBENCH_BENCH_IDENTIFY_PREDICTION_H_

// What the identified real-arm profile predicts out of sample (bench/identify/README.md):
// PID, RCSMC and CTPD (and every other law asked for that has a tuning box) re-tuned on the
// fitted exp1 by the common procedure (bench/tuning/tuner.h, the same box, budget and seed as
// `eodbench tune`), unless a --params file gives a law's parameters, then every controller on
// the fitted exp1-exp3, each cell of Tables 4-9 beside the paper's, and the paper's claims
// judged there.
// Then a second pass with the paper-like gains (baselines.h): PID and RCSMC fitted on the
// fitted exp1 to the paper's own rows for them, every controller on exp1-exp3 again with those,
// and the claims judged once more.

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench/identify/baselines.h"
#include "bench/identify/identify.h"
#include "bench/report/claims.h"
#include "bench/report/paper.h"
#include "bench/report/tables.h"

namespace eodbench {

// The step sizes that the paper's own exp2 numbers suggest (q1, q2, q3, deg): the first two
// steps of exp2 and exp3 set to these sizes, in our directions (a documented sensitivity,
// never the scenario itself).
inline constexpr std::array<double, 3> kPaperSizeSteps = {14.0, 10.0, 10.0};

// One cell of Tables 4-9: ours beside the paper's.
struct CellComparison {
  std::string experiment;                 // "exp1"
  std::string controller;                 // "abftsmc"
  Metric metric = Metric::kSettlingTime;  // of kPaperColumns: rmse_10s is the paper's RMSE,
                                          // iae_paper its IAE
  int joint = 1;                          // 1-based
  std::optional<double> ours;             // empty: never settled (or the run diverged)
  std::optional<double> paper;            // empty: the paper's dash
  bool in_sample = false;                 // one of the six fitted numbers
  std::optional<double> log_ratio;        // log(ours / paper) when both exist
};

struct PredictionOptions {
  int tune_budget = 150;        // as `eodbench tune`
  std::uint64_t tune_seed = 1;  // as `eodbench tune`
  // The second pass: BaselineOptions for each law of PaperBaselineLaws(). Without it,
  // Prediction's paper_like, cells_paper_like and claims_paper_like stay empty.
  bool paper_like = true;
  bool baseline_per_joint = true;
  int baseline_starts = BaselineOptions{}.starts;
  int baseline_polished = BaselineOptions{}.polished;
  int baseline_budget = BaselineOptions{}.budget;
  std::uint64_t baseline_seed = 1;
  // Laws run out of sample beside the paper's three (identify --controllers: a plugin's law,
  // ctpd), on the fitted exp1-exp3 only: they have no row of the paper to be compared with. Each
  // a closed-loop law of the catalog, none of kPaperControllers, each once.
  std::vector<std::string> others{};
  // identify --params NAME=FILE: NAME (one of kPaperControllers or `others`) runs out of sample
  // with its defaults and then FILE, instead of being re-tuned (PID, RCSMC, an other law with a
  // tuning box) or keeping its defaults (ABFTSMC). The paper-like pass fits its own gains.
  std::map<std::string, std::filesystem::path> params{};
  int jobs = 0;
  std::function<void(const std::string&)> progress;
};

struct Prediction {
  // "pid", "rcsmc", "ctpd" (and every other law with a tuning box) -> tuned gains (--params
  // form); a law given --params is not re-tuned
  std::map<std::string, nlohmann::json> tuned;
  std::vector<std::string> retuned;  // the keys of `tuned`, in the order they were tuned
  // The laws run out of sample (kPaperControllers, then PredictionOptions::others) and where
  // each took its parameters from: set "retuned" (tuned above), "defaults" (the catalog's: ABFTSMC
  // and a law without a tuning box) or "--params" with its file.
  std::vector<std::string> laws;
  std::vector<ParamsSource> params;
  // PredictionOptions::others on the fitted exp1-exp3: the cells of Tables 4-9 for them, without
  // the paper's values (it has none) and never in sample.
  std::vector<CellComparison> others;
  std::map<std::string, double> tuned_objective;
  std::vector<CellComparison> cells;             // every cell of Tables 4-9
  std::vector<CellComparison> paper_steps;       // exp2/exp3 with kPaperSizeSteps
  std::vector<ClaimVerdict> claims;              // on the fitted profile
  std::vector<ClaimVerdict> claims_paper_steps;  // the same, exp2/exp3 with paper-size steps
  // The second pass: "pid", "rcsmc" -> the paper-like gains (BaselineFit::gains), their J and
  // six numbers; every cell of Tables 4-9 with PID and RCSMC on those gains (their exp1
  // settling and RMSE cells are then in sample) and ABFTSMC as above; the claims there.
  std::map<std::string, BaselineFit> paper_like;
  std::vector<CellComparison> cells_paper_like;
  std::vector<ClaimVerdict> claims_paper_like;
  int evaluations = 0;
};

// The laws the second pass fits: the catalog's entries with PaperRole::kBaseline, in order.
std::vector<std::string> PaperBaselineLaws();

// The scenario document `document` as identification leaves it: the fit's values written in
// and the re-tuned gains as its "controllers" overrides (only those).
nlohmann::json FittedScenario(const nlohmann::json& document, const FitPoint& fit,
                              const std::map<std::string, nlohmann::json>& tuned);

// The text of a scenario file `text` (its key order kept) with FittedScenario's changes and a
// description saying where the values come from: what `identify --write-scenarios` writes.
std::string FittedScenarioText(std::string_view text, const std::string& file, const FitPoint& fit,
                               const std::map<std::string, nlohmann::json>& tuned);

// The file the paper-like gains of `law` are written to, under the scenarios folder
// `scenarios` (e.g. scenarios/): params/<law>-paper.json.
std::filesystem::path PaperBaselineParamsPath(const std::filesystem::path& scenarios,
                                              const std::string& law);

// The text of that file: a flat {"<parameter>": value or [q1, q2, q3]} object, as
// `run --params FILE` and `tables --params <law>=FILE` read it, with a "$description" (keys
// starting with '$' are ignored by that reader) naming what the gains are and their J.
std::string PaperBaselineParamsText(const std::string& law, const nlohmann::json& gains,
                                    double objective);

// exp2/exp3's document with its first two steps resized to kPaperSizeSteps.
nlohmann::json WithPaperSizeSteps(nlohmann::json document);

// `scenarios` = {exp1, exp2, exp3} of the real-arm profile, each with "paper" naming its
// paper experiment.
Prediction PredictRealArm(const std::array<std::filesystem::path, 3>& scenarios,
                          const FitPoint& fit, const PaperTables& paper,
                          const PredictionOptions& options);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IDENTIFY_PREDICTION_H_
