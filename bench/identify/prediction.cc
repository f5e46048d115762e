#include "bench/identify/prediction.h"

#include <algorithm>
#include <cmath>

#include "bench/catalog/control_laws.h"
#include "bench/io/format.h"
#include "bench/io/json_reader.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/experiment.h"
#include "bench/runner/job_pool.h"
#include "bench/scenario/scenario.h"
#include "bench/tuning/tuner.h"

namespace eodbench {
namespace {

constexpr std::array<const char*, 3> kRetuned = {"pid", "rcsmc", "ctpd"};

void Say(const PredictionOptions& options, const std::string& line) {
  if (options.progress) options.progress(line);
}

// "A", "A and B", "A, B and C".
std::string InWords(const std::vector<std::string>& names) {
  std::string words;
  for (size_t i = 0; i < names.size(); ++i) {
    words += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return words;
}

struct Case {
  nlohmann::json document;
  std::string file;
  std::filesystem::path folder;
  std::string controller;
  std::optional<std::filesystem::path> params_file{};  // identify --params
};

RunScore Score(const Case& c) {
  const Scenario scenario = ParseScenario(c.document, c.file, c.folder);
  const PreparedScenario prepared = PrepareScenario(scenario);
  const RunPlan built = MakeRunPlan(prepared, {.law = c.controller, .params_file = c.params_file});
  std::vector<JointMetrics> metrics;
  RunScore score;
  RunResult result;
  try {
    result = SimulateAndScore(prepared, *built.controller, &metrics, TraceDetail::kMetrics);
  } catch (const MujocoError&) {
    return score;
  }
  if (result.status != RunStatus::kOk || metrics.size() != kJoints) return score;
  score.ok = true;
  for (int j = 0; j < kJoints; ++j) score.joints[j] = std::move(metrics[j]);
  return score;
}

// `fitted`: the controllers whose exp1 settling and RMSE cells were fitted on (in sample).
// `controllers`: kPaperControllers, or laws the paper has no row for (no paper value, never in
// sample).
std::vector<CellComparison> Compare(const ScoreTable& ours, const PaperTables& paper,
                                    const std::vector<std::string>& experiments,
                                    const std::vector<std::string>& fitted = {"abftsmc"},
                                    const std::vector<std::string>& controllers = {
                                        kPaperControllers.begin(), kPaperControllers.end()}) {
  std::vector<CellComparison> cells;
  for (const std::string& experiment : experiments) {
    const PaperExperiment* p = paper.Find(experiment);
    if (p == nullptr) continue;
    for (const std::string& controller : controllers) {
      const RunScore& run = ours.at(experiment).at(controller);
      const bool in_paper = std::find(kPaperControllers.begin(), kPaperControllers.end(),
                                      controller) != kPaperControllers.end();
      for (const PaperColumn& column : kPaperColumns) {
        for (int j = 0; j < kJoints; ++j) {
          CellComparison c;
          c.experiment = experiment;
          c.controller = controller;
          c.metric = column.metric;
          c.joint = j + 1;
          if (in_paper) c.paper = (p->*column.table).at(controller)[j];
          if (run.ok) c.ours = MetricValue(column.metric, run.joints[j]);
          c.in_sample = experiment == "exp1" && column.metric != Metric::kIaePaper &&
                        std::find(fitted.begin(), fitted.end(), controller) != fitted.end();
          if (c.ours && c.paper && *c.ours > 0.0 && *c.paper > 0.0) {
            c.log_ratio = std::log(*c.ours / *c.paper);
          }
          cells.push_back(c);
        }
      }
    }
  }
  return cells;
}

}  // namespace

nlohmann::json FittedScenario(const nlohmann::json& document, const FitPoint& fit,
                              const std::map<std::string, nlohmann::json>& tuned) {
  nlohmann::json d = WithPoint(document, fit);
  d["controllers"] = nlohmann::json::object();
  for (const auto& [name, gains] : tuned) d["controllers"][name] = gains;
  return d;
}

std::string FittedScenarioText(std::string_view text, const std::string& file, const FitPoint& fit,
                               const std::map<std::string, nlohmann::json>& tuned) {
  ParseJsonText(text, file);  // the same errors as every other reader
  nlohmann::ordered_json d = nlohmann::ordered_json::parse(text);
  WritePoint(d, fit);
  nlohmann::ordered_json controllers = nlohmann::ordered_json::object();
  for (const auto& [name, gains] : tuned)
    controllers[name] = nlohmann::ordered_json::parse(gains.dump());
  d["controllers"] = controllers;
  std::string description = d.value("description", std::string());
  const size_t cut = description.find(" on the real arm");
  if (cut != std::string::npos) description.resize(cut);
  std::vector<std::string> retuned;
  for (const auto& [name, gains] : tuned) {
    const LawEntry* entry = FindInCatalog(name);
    retuned.push_back(entry != nullptr ? entry->Label() : name);
  }
  d["description"] =
      description +
      " on the real arm: the effects identified against the paper's "
      "exp1 ABFTSMC row" +
      (retuned.empty() ? "" : ", " + InWords(retuned) + " re-tuned on the fitted exp1") +
      " (eodbench identify; reports/real-arm.md).";
  return d.dump(2) + "\n";
}

std::vector<std::string> PaperBaselineLaws() {
  std::vector<std::string> laws;
  for (const LawEntry& entry : Catalog()) {
    if (entry.paper == PaperRole::kBaseline) laws.push_back(entry.law.name);
  }
  return laws;
}

std::filesystem::path PaperBaselineParamsPath(const std::filesystem::path& scenarios,
                                              const std::string& law) {
  return scenarios / "params" / (law + "-paper.json");
}

std::string PaperBaselineParamsText(const std::string& law, const nlohmann::json& gains,
                                    double objective) {
  const std::string label = CatalogEntryOrThrow(law, "--controller").Label();
  nlohmann::ordered_json d = nlohmann::ordered_json::object();
  d["$description"] =
      label + " gains fitted so that " + label +
      " on the real-arm exp1 comes as close as it can to the paper's own exp1 row for " + label +
      " (Tables 4-5: settling time and RMSE per joint): J = " + FormatFixed(objective, 4) +
      ", the sum of log^2(ours/paper) over the six numbers (eodbench identify; "
      "bench/identify/README.md, \"The paper's baselines\"). Not a fair tuning: the fairly "
      "tuned gains are the real-arm scenarios' \"controllers\".";
  const nlohmann::ordered_json values = nlohmann::ordered_json::parse(gains.dump());
  for (const auto& [key, value] : values.items()) d[key] = value;
  return d.dump(2) + "\n";
}

nlohmann::json WithPaperSizeSteps(nlohmann::json document) {
  nlohmann::json& table = document["reference"]["table"];
  const nlohmann::json pose = document["initial_pose"];
  for (int j = 0; j < kJoints; ++j) {
    const double q0 = pose[j].get<double>();
    const double a = table[0]["q"][j].get<double>();
    const double b = table[1]["q"][j].get<double>();
    const double first = q0 + std::copysign(kPaperSizeSteps[j], a - q0);
    table[0]["q"][j] = first;
    table[1]["q"][j] = first + std::copysign(kPaperSizeSteps[j], b - a);
  }
  return document;
}

Prediction PredictRealArm(const std::array<std::filesystem::path, 3>& scenarios,
                          const FitPoint& fit, const PaperTables& paper,
                          const PredictionOptions& options) {
  Prediction r;
  std::array<nlohmann::json, 3> documents;
  for (size_t i = 0; i < scenarios.size(); ++i) documents[i] = ReadJsonFile(scenarios[i]);

  // The laws that run out of sample, and the laws re-tuned: PID, RCSMC, CTPD and every other law
  // with a tuning box, but none given a --params file.
  for (const char* law : kPaperControllers) r.laws.push_back(law);
  r.laws.insert(r.laws.end(), options.others.begin(), options.others.end());
  std::vector<std::string> retuned;
  for (const char* law : kRetuned) {
    if (!options.params.contains(law)) retuned.push_back(law);
  }
  for (const std::string& law : options.others) {
    const LawEntry& entry = CatalogEntryOrThrow(law, "--controllers");
    if (std::find(retuned.begin(), retuned.end(), law) == retuned.end() && !entry.tuning.empty() &&
        !options.params.contains(law)) {
      retuned.push_back(law);
    }
  }
  auto params_file = [&](const std::string& law) -> std::optional<std::filesystem::path> {
    const auto it = options.params.find(law);
    if (it == options.params.end()) return std::nullopt;
    return it->second;
  };

  r.retuned = retuned;

  // 1. Re-tune them on the fitted exp1 from a clean slate (no overrides), one job each.
  {
    const Scenario exp1 = ParseScenario(FittedScenario(documents[0], fit, {}),
                                        scenarios[0].string(), scenarios[0].parent_path());
    const PreparedScenario prepared = PrepareScenario(exp1);
    std::vector<TuningResult> results(retuned.size());
    TuningOptions tuning;
    tuning.budget = options.tune_budget;
    tuning.seed = options.tune_seed;
    if (!retuned.empty()) {
      Say(options, "identify: re-tuning " + InWords(retuned) + " on the fitted exp1 (" +
                       std::to_string(tuning.budget) + " simulations each)");
      RunJobs(retuned.size(), JobThreads(options.jobs, retuned.size()), [&](size_t i) {
        results[i] = Tune(prepared, MakeRunPlan(prepared, {.law = retuned[i]}), tuning);
      });
    }
    for (size_t i = 0; i < retuned.size(); ++i) {
      const LawEntry& entry = CatalogEntryOrThrow(retuned[i], "--controller");
      nlohmann::json gains = nlohmann::json::object();
      for (const TunedParameter& t : entry.tuning) {
        gains[t.name] = FindParameter(results[i].parameters, t.name)->value[0];
      }
      r.tuned[retuned[i]] = gains;
      r.tuned_objective[retuned[i]] = results[i].best_objective;
      r.evaluations += results[i].evaluations + 3;  // defaults, start, final score
    }
    for (const std::string& law : r.laws) {
      if (const auto file = params_file(law)) {
        r.params.push_back({"--params", *file});
      } else {
        r.params.push_back({r.tuned.contains(law) ? "retuned" : "defaults", std::nullopt});
      }
    }

    // 1b. The paper-like gains, on the same exp1, one law after the other.
    if (options.paper_like) {
      for (const std::string& law : PaperBaselineLaws()) {
        BaselineOptions b;
        b.per_joint = options.baseline_per_joint;
        b.starts = options.baseline_starts;
        b.polished = options.baseline_polished;
        b.budget = options.baseline_budget;
        b.seed = options.baseline_seed;
        b.jobs = options.jobs;
        b.progress = options.progress;
        BaselineFit f = FitPaperBaseline(prepared, law, PaperRowTarget(paper, law, "--paper"), b);
        r.evaluations += f.evaluations;
        r.paper_like.emplace(law, std::move(f));
      }
    }
  }

  // 2. Every controller on every experiment, on exp2/exp3 with paper-size steps, and the
  // paper-like laws on every experiment with their paper-like gains.
  enum class Variant { kFitted, kPaperSteps, kPaperLike };
  std::map<std::string, nlohmann::json> paper_like;
  for (const auto& [law, f] : r.paper_like) paper_like[law] = f.gains;
  std::vector<Case> cases;
  std::vector<std::pair<std::string, Variant>> keys;  // paper experiment, variant
  for (const Variant variant : {Variant::kFitted, Variant::kPaperSteps, Variant::kPaperLike}) {
    if (variant == Variant::kPaperLike && paper_like.empty()) continue;
    for (size_t i = 0; i < scenarios.size(); ++i) {
      if (variant == Variant::kPaperSteps && i == 0) continue;
      nlohmann::json d =
          FittedScenario(documents[i], fit, variant == Variant::kPaperLike ? paper_like : r.tuned);
      if (variant == Variant::kPaperSteps) d = WithPaperSizeSteps(d);
      const std::string experiment = d.value("paper", d.value("name", ""));
      for (const std::string& controller : r.laws) {
        const bool other = std::find(options.others.begin(), options.others.end(), controller) !=
                           options.others.end();
        if (other && variant != Variant::kFitted) continue;
        if (variant == Variant::kPaperLike && !paper_like.contains(controller)) continue;
        // The paper-like pass runs its fitted gains, whatever --params says.
        cases.push_back({d, scenarios[i].string(), scenarios[i].parent_path(), controller,
                         variant == Variant::kPaperLike ? std::nullopt : params_file(controller)});
        keys.emplace_back(experiment, variant);
      }
    }
  }
  std::vector<RunScore> scores(cases.size());
  RunJobs(cases.size(), JobThreads(options.jobs, cases.size()),
          [&](size_t i) { scores[i] = Score(cases[i]); });
  r.evaluations += static_cast<int>(cases.size());
  std::map<Variant, ScoreTable> tables;
  for (size_t i = 0; i < cases.size(); ++i) {
    tables[keys[i].second][keys[i].first][cases[i].controller] = scores[i];
  }
  const ScoreTable& table = tables[Variant::kFitted];
  ScoreTable& table_steps = tables[Variant::kPaperSteps];
  table_steps["exp1"] = table.at("exp1");  // the claims on exp1 are judged as they are
  r.cells = Compare(table, paper, {"exp1", "exp2", "exp3"});
  if (!options.others.empty())
    r.others = Compare(table, paper, {"exp1", "exp2", "exp3"}, {}, options.others);
  r.paper_steps = Compare(table_steps, paper, {"exp2", "exp3"});
  r.claims = EvaluateClaims(PaperClaims(), table);
  r.claims_paper_steps = EvaluateClaims(PaperClaims(), table_steps);
  if (!paper_like.empty()) {
    // The other controllers (ABFTSMC) as they ran in the first pass.
    ScoreTable& table_like = tables[Variant::kPaperLike];
    for (const auto& [experiment, runs] : table) {
      for (const auto& [controller, score] : runs) {
        if (!paper_like.contains(controller)) table_like[experiment][controller] = score;
      }
    }
    std::vector<std::string> fitted = {"abftsmc"};
    for (const auto& [law, gains] : paper_like) fitted.push_back(law);
    r.cells_paper_like = Compare(table_like, paper, {"exp1", "exp2", "exp3"}, fitted);
    r.claims_paper_like = EvaluateClaims(PaperClaims(), table_like);
  }
  Say(options, "identify: " + std::to_string(cases.size()) + " out-of-sample runs done");
  return r;
}

}  // namespace eodbench
