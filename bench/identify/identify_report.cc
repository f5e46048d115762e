#include "bench/identify/identify_report.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench/catalog/control_laws.h"
#include "bench/identify/baselines.h"
#include "bench/identify/settling_readings.h"
#include "bench/io/format.h"

namespace eodbench {
namespace {

constexpr std::array<const char*, 6> kCellNames = {"settling q1", "settling q2", "settling q3",
                                                   "rmse_10s q1", "rmse_10s q2", "rmse_10s q3"};
std::string Key(Effect effect) { return std::string(EffectInfo(effect).key); }

// An effect's prior range as the docs write it: "5–30 N·m", "0.5–3°", "1–3" (samples); a
// ratio's ends to the same decimals, "1.0–1.4".
std::string PriorText(Effect effect) {
  const EffectEntry& e = EffectInfo(effect);
  std::string low = FormatExact(e.prior.min);
  std::string high = FormatExact(e.prior.max);
  if (e.unit.empty()) {
    auto decimals = [](const std::string& s) {
      const size_t dot = s.find('.');
      return dot == std::string::npos ? 0 : static_cast<int>(s.size() - dot - 1);
    };
    const int d = std::max(decimals(low), decimals(high));
    low = FormatFixed(e.prior.min, d);
    high = FormatFixed(e.prior.max, d);
  }
  const std::string unit = e.unit == "N m"   ? " N·m"
                           : e.unit == "deg" ? "°"
                           : e.unit == "V"   ? " V"
                                             : "";
  return low + "–" + high + unit;
}

nlohmann::json ValuesJson(const FitPoint& p) {
  nlohmann::json v = nlohmann::json::object();
  for (int k = 0; k < kFitDimensions; ++k) v[Key(kFitEffects[k])] = p.x[k];
  v[Key(kFitLatency)] = p.latency;
  return v;
}

nlohmann::json EvaluationJson(const FitPoint& p, const FitEvaluation& e) {
  nlohmann::json settled = nlohmann::json::array();
  for (bool s : e.settled) settled.push_back(s);
  return {{"values", ValuesJson(p)}, {"ok", e.ok},         {"objective", e.objective},
          {"ours", e.ours},          {"settled", settled}, {"log_ratio", e.log_ratio}};
}

nlohmann::json Optional(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json CellJson(const CellComparison& c) {
  return {{"experiment", c.experiment},
          {"controller", c.controller},
          {"metric", std::string(MetricKey(c.metric))},
          {"joint", c.joint},
          {"ours", Optional(c.ours)},
          {"paper", Optional(c.paper)},
          {"in_sample", c.in_sample},
          {"log_ratio", Optional(c.log_ratio)}};
}

nlohmann::json ClaimsJson(const std::vector<ClaimVerdict>& claims) {
  nlohmann::json a = nlohmann::json::array();
  for (const ClaimVerdict& v : claims) a.push_back(ClaimVerdictJson(v));
  return a;
}

nlohmann::json SummaryJson(const std::vector<TableSummary>& summaries) {
  nlohmann::json a = nlohmann::json::array();
  for (const TableSummary& s : summaries) {
    a.push_back({{"table", s.table},
                 {"experiment", s.experiment},
                 {"cells", s.cells},
                 {"settling_mismatch", s.settling_mismatch},
                 {"median_abs_log_ratio", s.median_abs},
                 {"worst_abs_log_ratio", s.worst_abs},
                 {"worst_cell", s.worst_cell}});
  }
  return a;
}

nlohmann::json ReadingsJson(const FitResult& fit) {
  nlohmann::json readings = nlohmann::json::array();
  for (const ReadingEvaluation& r : fit.readings) {
    nlohmann::json e = EvaluationJson(fit.best, r.at);
    e.erase("values");
    e["reading"] = SettlingReadingKey(r.reading);
    e["meaning"] = SettlingReadingDescription(r.reading);
    nlohmann::json infeasible = nlohmann::json::array();
    for (const SettlingCapCell& c : fit.caps) {
      if (c.reading != r.reading || !c.infeasible) continue;
      infeasible.push_back(
          {{"controller", c.controller},
           {"joint", c.joint},
           {"paper_settling_time",
            c.paper_settling ? nlohmann::json(*c.paper_settling) : nlohmann::json(nullptr)},
           {"paper_rmse_10s", c.paper_rmse},
           {"cap", c.cap}});
    }
    e["infeasible_paper_cells"] = infeasible;
    readings.push_back(e);
  }
  return {{"slew_deg_s", kNoLoadJointSpeed}, {"readings", readings}};
}

std::string Num(const std::optional<double>& v, int digits = 3) {
  return v ? FormatFixed(*v, digits) : std::string("—");
}

std::string Verdict(const std::optional<bool>& holds) {
  return !holds ? "not judged (a run is missing)" : (*holds ? "holds" : "does not hold");
}

// A bar of width proportional to J (capped), for the profile tables.
std::string Bar(double value, double top) {
  const int n = top > 0.0 ? static_cast<int>(std::lround(24.0 * std::min(value, top) / top)) : 0;
  return std::string(static_cast<size_t>(n), '#');
}

std::string FormatValue(int k, double v) {
  return FormatFixed(v, k < kFitDimensions ? kFitDecimals[k] : 0);
}

void CellsTable(std::ostringstream& md, const std::vector<CellComparison>& cells,
                const std::string& experiment) {
  md << "| controller | metric | joint | paper | ours | log(ours/paper) | "
        "|\n|---|---|---|---|---|---|---|\n";
  for (const CellComparison& c : cells) {
    if (c.experiment != experiment) continue;
    md << "| " << c.controller << " | " << MetricKey(c.metric) << " | q" << c.joint << " | "
       << Num(c.paper) << " | " << Num(c.ours) << " | " << Num(c.log_ratio) << " | "
       << (c.in_sample ? "fitted" : "out of sample") << " |\n";
  }
  md << "\n";
}

// The name of a law in the reports' prose: the catalog's label for a law of the paper, else its
// CLI name (as tables.md names it).
std::string LawName(const std::string& law) {
  const LawEntry* entry = FindInCatalog(law);
  return entry != nullptr && entry->paper != PaperRole::kNone ? entry->Label() : law;
}

// "A", "A and B", "A, B and C".
std::string InWords(const std::vector<std::string>& names) {
  std::string words;
  for (size_t i = 0; i < names.size(); ++i) {
    words += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return words;
}

// Which parameters every law ran out of sample with: re-tuned, its defaults, or a --params file.
std::string OutOfSampleParams(const IdentifyProcedure& procedure, const Prediction& p) {
  std::vector<std::string> retuned, defaults, files;
  for (const std::string& law : p.retuned) retuned.push_back(LawName(law));
  for (size_t c = 0; c < p.laws.size(); ++c) {
    if (p.params[c].file) {
      files.push_back(LawName(p.laws[c]) + " `" + p.params[c].file->generic_string() + "`");
    } else if (p.params[c].set == "defaults") {
      defaults.push_back(LawName(p.laws[c]));
    }
  }
  std::string text;
  if (!retuned.empty()) {
    text += InWords(retuned) + (retuned.size() == 1 ? " was" : " were") +
            " re-tuned on the fitted exp1 by the common procedure (`eodbench tune`: the same "
            "boxes, " +
            std::to_string(procedure.tune_budget) + " simulations, seed " +
            std::to_string(procedure.tune_seed) + ")";
  }
  if (defaults.size() == 1 && defaults[0] == "ABFTSMC") {
    text += (text.empty() ? "" : "; ") + std::string("ABFTSMC keeps Table 3's gains");
  } else if (!defaults.empty()) {
    text += (text.empty() ? "" : "; ") + InWords(defaults) +
            (defaults.size() == 1 ? " keeps its" : " keep their") + " catalog defaults";
  }
  if (!files.empty()) {
    text += (text.empty() ? "" : "; ") + InWords(files) + (files.size() == 1 ? " runs" : " run") +
            " with a parameter file instead (`--params`)";
  }
  return text + ".";
}

void ClaimsTable(std::ostringstream& md, const std::vector<ClaimVerdict>& claims) {
  md << "| claim | on this profile | evidence |\n|---|---|---|\n";
  for (const ClaimVerdict& v : claims) {
    md << "| " << v.text << " | " << Verdict(v.holds) << " | " << v.evidence << " |\n";
  }
  md << "\n";
}

// J at the fit under each reading of the paper's settling time, and the paper's exp1 cells that
// the motor's slew makes infeasible under each.
void ReadingsMarkdown(std::ostringstream& md, const FitResult& fit) {
  if (fit.readings.empty()) return;
  md << "## Settling readings\n\nThe paper's settling time (\"converge and stabilize within a "
        "range of 2.5 % with respect to the origin\") can be read three ways "
        "(bench/identify/README.md, \"Settling readings and the slew cap\"). The fit uses the "
        "first, the benchmark's own; here is the same arm's J under each, the RMSEs unchanged:"
        "\n\n| reading | settling q1 | q2 | q3 | J | paper cells infeasible under it |\n"
        "|---|---|---|---|---|---|\n";
  const SettlingReading* best = nullptr;
  double best_j = 0.0;
  for (const ReadingEvaluation& r : fit.readings) {
    std::string meaning(SettlingReadingDescription(r.reading));
    for (size_t i = meaning.find('|'); i != std::string::npos; i = meaning.find('|', i + 2))
      meaning.replace(i, 1, "\\|");
    md << "| `" << SettlingReadingKey(r.reading) << "`: " << meaning << " |";
    for (int j = 0; j < kJoints; ++j) {
      md << " " << FormatFixed(r.at.ours[j], 3) << (r.at.settled[j] ? "" : " (never)") << " |";
    }
    int infeasible = 0;
    for (const SettlingCapCell& c : fit.caps) infeasible += c.reading == r.reading && c.infeasible;
    md << " " << FormatFixed(r.at.objective, 4) << " | " << infeasible << " of 9 |\n";
    if (best == nullptr || r.at.objective < best_j) {
      best = &r.reading;
      best_j = r.at.objective;
    }
  }
  md << "\nA settling time T under a reading whose band holds to the end caps the 10 s RMSE: the "
        "error changes no faster than the motor's no-load speed ("
     << FormatExact(kNoLoadJointSpeed)
     << " °/s) plus the reference's, so it cannot have been further out before T than it could "
        "recover by T, nor further than it could have grown from e(0). The paper's exp1 cells "
        "whose RMSE (Table 5) is above the cap of their own settling time (Table 4) cannot have "
        "both numbers under that reading:\n\n| reading | cell | paper settling | paper RMSE | "
        "cap |\n|---|---|---|---|---|\n";
  for (const SettlingCapCell& c : fit.caps) {
    if (!c.infeasible) continue;
    md << "| `" << SettlingReadingKey(c.reading) << "` | " << c.controller << " q" << c.joint
       << " | " << Num(c.paper_settling) << " s | " << FormatFixed(c.paper_rmse, 3) << "° | "
       << FormatFixed(c.cap, 3) << "° |\n";
  }
  md << "\nAt the fit, J is lowest under `" << SettlingReadingKey(*best)
     << "`. Only `first_entry` leaves every paper cell feasible, since it puts no bound on the "
        "error after the first entry. The benchmark keeps `stays` as its definition: the fit "
        "is made under it, and a reading chosen for fitting this arm's numbers better would "
        "be chosen after the fact.\n\n";
}

int Holding(const std::vector<ClaimVerdict>& claims) {
  return static_cast<int>(std::count_if(
      claims.begin(), claims.end(), [](const ClaimVerdict& v) { return v.holds.value_or(false); }));
}

void SummaryTable(std::ostringstream& md, const std::vector<TableSummary>& summaries) {
  md << "| table | experiment | cells | median | worst | worst cell | settled on one side only |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const TableSummary& s : summaries) {
    md << "| " << s.table << " | " << s.experiment << " | " << s.cells << " | "
       << FormatFixed(s.median_abs, 3) << " | " << FormatFixed(s.worst_abs, 3) << " | "
       << s.worst_cell << " | " << s.settling_mismatch << " |\n";
  }
  md << "\n";
}

std::string Gain(const nlohmann::json& v) {
  if (v.is_array()) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i)
      s += (i ? ", " : "") + FormatSignificant(v[i].get<double>(), 4);
    return s;
  }
  return v.is_number() ? FormatSignificant(v.get<double>(), 4) : v.dump();
}

// The paper-like gains: how far from the fair ones, how well they reproduce the paper's rows
// out of sample, and the claims judged against them beside the fair baselines.
void BaselinesMarkdown(std::ostringstream& md, const Prediction& p, const PaperTables& paper) {
  if (p.paper_like.empty()) return;
  md << "## The paper's baselines, explained\n\nThe paper publishes no gains for PID and "
        "RCSMC. Here their gains are fitted so that each law, on the fitted exp1, reproduces the "
        "paper's own exp1 row for it (Tables 4-5), with the same objective J as the arm's fit "
        "(bench/identify/README.md, \"The paper's baselines\"): the *paper-like* gains, shipped "
        "as `scenarios/params/<law>-paper.json` (`--params`). The fairly tuned gains are the "
        "common procedure's on the same arm.\n\n| law | J | settling q1/q2/q3 (paper) | "
        "rmse_10s q1/q2/q3 (paper) |\n|---|---|---|---|\n";
  for (const auto& [law, b] : p.paper_like) {
    md << "| " << law << " | " << FormatFixed(b.at_best.objective, 3) << " |";
    for (int half = 0; half < 2; ++half) {
      md << " ";
      for (int j = 0; j < kJoints; ++j) {
        const int i = 3 * half + j;
        md << (j ? " / " : "") << FormatFixed(b.at_best.ours[i], 3)
           << (half == 0 && !b.at_best.settled[j] ? " (never)" : "") << " ("
           << FormatFixed(b.target[i], 3) << ")";
      }
      md << " |";
    }
    md << "\n";
  }
  md << "\nHow far the paper-like gains are from the fairly tuned ones (per joint q1, q2, q3; "
        "ratio = paper-like / fair):\n\n| law | gain | paper-like | fairly tuned | ratio |\n"
        "|---|---|---|---|---|\n";
  for (const auto& [law, b] : p.paper_like) {
    const auto fair = p.tuned.find(law);
    if (fair == p.tuned.end()) continue;
    for (const auto& [gain, ratios] : GainRatios(b.gains, fair->second)) {
      std::string r;
      for (size_t i = 0; i < ratios.size(); ++i)
        r += (i ? ", " : "") + FormatSignificant(ratios[i], 2);
      md << "| " << law << " | " << gain << " | " << Gain(b.gains[gain]) << " | "
         << Gain(fair->second[gain]) << " | " << r << " |\n";
    }
  }
  md << "\nOut of sample with the paper-like PID and RCSMC (ABFTSMC as before; PID's and RCSMC's "
        "exp1 settling and RMSE cells are now fitted, so they leave Tables 4-5), per paper "
        "table:\n\n";
  SummaryTable(md, SummarizeTables(p.cells_paper_like, paper));
  md << "The paper's claims judged twice: against the fairly tuned baselines and against the "
        "paper-like ones. "
     << Holding(p.claims) << " of " << p.claims.size() << " hold against the fair ones, "
     << Holding(p.claims_paper_like) << " of " << p.claims_paper_like.size()
     << " against the paper-like ones.\n\n| claim | fair baselines | paper-like baselines | "
        "evidence (paper-like) |\n|---|---|---|---|\n";
  for (size_t i = 0; i < p.claims.size() && i < p.claims_paper_like.size(); ++i) {
    md << "| " << p.claims[i].text << " | " << Verdict(p.claims[i].holds) << " | "
       << Verdict(p.claims_paper_like[i].holds) << " | " << p.claims_paper_like[i].evidence
       << " |\n";
  }
  md << "\n";
}

}  // namespace

std::vector<TableSummary> SummarizeTables(const std::vector<CellComparison>& cells,
                                          const PaperTables& paper) {
  std::vector<TableSummary> out;
  for (const PaperExperiment& p : paper.experiments) {
    for (int errors = 0; errors < 2; ++errors) {
      TableSummary s;
      s.table = errors ? p.table_errors : p.table_settling;
      s.experiment = p.name;
      std::vector<double> a;
      for (const CellComparison& c : cells) {
        if (c.experiment != p.name || c.in_sample) continue;
        if ((c.metric == Metric::kSettlingTime) == (errors == 1)) continue;
        if (c.metric == Metric::kSettlingTime && c.ours.has_value() != c.paper.has_value()) {
          ++s.settling_mismatch;
        }
        if (!c.log_ratio) continue;
        const double v = std::abs(*c.log_ratio);
        if (v > s.worst_abs || a.empty()) {
          s.worst_abs = v;
          s.worst_cell = c.controller + " q" + std::to_string(c.joint) + " " +
                         std::string(MetricKey(c.metric));
        }
        a.push_back(v);
      }
      if (a.empty() && s.settling_mismatch == 0) continue;
      s.cells = static_cast<int>(a.size());
      if (!a.empty()) {
        std::sort(a.begin(), a.end());
        const size_t n = a.size();
        s.median_abs = n % 2 ? a[n / 2] : 0.5 * (a[n / 2 - 1] + a[n / 2]);
      }
      out.push_back(s);
    }
  }
  return out;
}

nlohmann::json IdentificationJson(const IdentifyProcedure& procedure, const FitResult& fit,
                                  const std::optional<Prediction>& prediction,
                                  const PaperTables& paper) {
  nlohmann::json bounds = nlohmann::json::object();
  for (int k = 0; k < kFitDimensions; ++k) {
    bounds[Key(kFitEffects[k])] = {procedure.bounds.continuous[k].lower,
                                   procedure.bounds.continuous[k].upper};
  }
  bounds[Key(kFitLatency)] = procedure.bounds.latency;
  nlohmann::json profiles = nlohmann::json::array();
  for (size_t k = 0; k < fit.profiles.size(); ++k) {
    const Profile& p = fit.profiles[k];
    const EffectEntry& e = EffectInfo(k < kFitDimensions ? kFitEffects[k] : kFitLatency);
    profiles.push_back(
        {{"key", p.key},
         {"prior", {e.prior.min, e.prior.max}},
         {"values", p.values},
         {"objective", p.objective},
         {"identified", {p.identified_min, p.identified_max}},
         {"verdict", p.verdict},
         {"slice",
          {{"values", p.slice_values}, {"objective", p.slice}, {"verdict", p.slice_verdict}}}});
  }
  nlohmann::json basins = nlohmann::json::array();
  for (const Basin& b : fit.basins) {
    nlohmann::json e = EvaluationJson(b.point, b.at);
    e["latencies"] = b.latencies;
    e["starts"] = b.starts;
    basins.push_back(e);
  }
  nlohmann::json evidence = nlohmann::json::array();
  for (const EvidenceArm& a : fit.evidence) {
    evidence.push_back(
        {{"label", a.label}, {"values", ValuesJson(a.point)}, {"objective", a.objective}});
  }
  nlohmann::json j = {
      {"procedure",
       {{"scenario", procedure.scenario},
        {"paper", procedure.paper},
        {"controller", "abftsmc"},
        {"objective",
         "sum over q1-q3 of log^2(settling_time / paper) + log^2(rmse_10s / paper); a "
         "joint that never settles scores the run's duration; a diverged run scores " +
             FormatExact(kFailedObjective)},
        {"method",
         "per latency of the grid: seeded Latin hypercube of `starts` points, every one "
         "polished by a seeded Nelder-Mead of `budget` evaluations, the best `finalists` by "
         "`final_budget` more; basins: polished points "
         "within delta of the best, merged when the path between them rises less than delta; "
         "the best, rounded to the scenario files' decimals; profiles re-optimise every other "
         "parameter (`profile_budget` evaluations) at each of `profile_points` values, the ends "
         "of each identified range bisected `refine` times"},
        {"bounds", bounds},
        {"starts", procedure.options.starts},
        {"budget", procedure.options.budget},
        {"finalists", procedure.options.finalists},
        {"final_budget", procedure.options.final_budget},
        {"seed", procedure.options.seed},
        {"profile_points", procedure.options.profile_points},
        {"profile_budget", procedure.options.profile_budget},
        {"refine", procedure.options.refine},
        {"delta", procedure.options.delta},
        {"polished", fit.polished},
        {"evaluations", fit.evaluations}}},
      {"target",
       {{"settling_time", std::vector<double>(fit.target.begin(), fit.target.begin() + 3)},
        {"rmse_10s", std::vector<double>(fit.target.begin() + 3, fit.target.end())}}},
      {"before", EvaluationJson(fit.start, fit.at_start)},
      {"fit", EvaluationJson(fit.best, fit.at_best)},
      {"fit_unrounded_objective", fit.best_unrounded},
      {"threshold", fit.threshold},
      {"basins", basins},
      {"objective_per_latency", nlohmann::json::object()},
      {"profiles", profiles},
      {"evidence_set", evidence},
      {"settling_readings", ReadingsJson(fit)},
  };
  for (size_t g = 0; g < procedure.bounds.latency.size(); ++g) {
    j["objective_per_latency"][std::to_string(procedure.bounds.latency[g])] =
        fit.best_per_latency[g];
  }
  if (prediction) {
    nlohmann::json cells = nlohmann::json::array();
    for (const CellComparison& c : prediction->cells) cells.push_back(CellJson(c));
    nlohmann::json steps = nlohmann::json::array();
    for (const CellComparison& c : prediction->paper_steps) steps.push_back(CellJson(c));
    j["retuned"] = {{"procedure",
                     {{"budget", procedure.tune_budget},
                      {"seed", procedure.tune_seed},
                      {"scenario", "the fitted exp1"}}},
                    {"gains", prediction->tuned},
                    {"objective", prediction->tuned_objective}};
    nlohmann::json others = nlohmann::json::array();
    for (const CellComparison& c : prediction->others) others.push_back(CellJson(c));
    j["out_of_sample"] = {{"params", ParamsSourcesJson(prediction->laws, prediction->params)},
                          {"cells", cells},
                          {"summary", SummaryJson(SummarizeTables(prediction->cells, paper))},
                          {"claims", ClaimsJson(prediction->claims)},
                          {"others", others}};
    nlohmann::json baselines = nlohmann::json::object();
    for (const auto& [law, b] : prediction->paper_like) {
      nlohmann::json e = EvaluationJson(FitPoint{}, b.at_best);
      e.erase("values");
      e["gains"] = b.gains;
      e["per_joint"] = b.per_joint;
      e["evaluations"] = b.evaluations;
      const auto fair = prediction->tuned.find(law);
      if (fair != prediction->tuned.end()) e["ratio_to_fair"] = GainRatios(b.gains, fair->second);
      baselines[law] = e;
    }
    if (!prediction->paper_like.empty()) {
      nlohmann::json like = nlohmann::json::array();
      for (const CellComparison& c : prediction->cells_paper_like) like.push_back(CellJson(c));
      j["paper_like"] = {
          {"baselines", baselines},
          {"out_of_sample",
           {{"cells", like},
            {"summary", SummaryJson(SummarizeTables(prediction->cells_paper_like, paper))},
            {"claims", ClaimsJson(prediction->claims_paper_like)}}}};
    }
    j["paper_size_steps"] = {
        {"steps_deg", kPaperSizeSteps},
        {"cells", steps},
        {"summary", SummaryJson(SummarizeTables(prediction->paper_steps, paper))},
        {"claims", ClaimsJson(prediction->claims_paper_steps)}};
  }
  return j;
}

std::string RealArmMarkdown(const IdentifyProcedure& procedure, const FitResult& fit,
                            const std::optional<Prediction>& prediction, const PaperTables& paper) {
  std::ostringstream md;
  const FitOptions& o = procedure.options;
  md << "# The real-arm profile, identified against the paper\n\n"
     << "Generated by `eodbench identify` (bench/identify/README.md defines the objective, the "
        "bounds and the method); do not edit by hand. The numbers are in "
        "reports/identification.json.\n\n"
     << "ABFTSMC, with the paper's Table 3 gains, runs on `" << procedure.scenario
     << "`. Six plant values are fitted so that its settling times and 10 s RMSEs match the "
        "paper's Tables 4-5 ABFTSMC row: J = Σ log²(ours / paper) over those six numbers. "
     << "Method: for each latency of the grid, a seeded Latin hypercube of " << o.starts
     << " points, every one polished by " << o.budget << " Nelder-Mead evaluations ("
     << fit.polished << " starts in all), the best " << o.finalists << " by " << o.final_budget
     << " more; then every parameter's profile, the others "
        "re-optimised at each point ("
     << o.profile_budget << " evaluations each) on " << o.profile_points
     << " values plus the fit's, each end of its identified range bisected " << o.refine
     << " times. Seed " << o.seed << ", " << fit.evaluations << " simulations in all.\n\n"
     << "**Δ = " << FormatExact(o.delta)
     << "**: an arm whose J is within Δ of the best explains the paper's numbers as well "
        "(bench/identify/README.md, \"How close is close enough\"). The best J found is "
     << FormatFixed(std::min(fit.best_unrounded, fit.at_best.objective), 4)
     << ", so the band is J ≤ " << FormatFixed(fit.threshold, 4)
     << ". The *identified range* of a parameter is where its profile stays in the band; a "
        "parameter whose identified range holds its whole prior range is *not identified*.\n\n";

  md << "## The fit\n\n| parameter | prior range | searched (physics) | before | fitted | "
        "identified range | profile | slice (others frozen) |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (size_t k = 0; k < fit.profiles.size(); ++k) {
    const bool latency = k == kFitDimensions;
    const Profile& p = fit.profiles[k];
    const Effect effect = latency ? kFitLatency : kFitEffects[k];
    md << "| `" << Key(effect) << "` | " << PriorText(effect) << " | ";
    if (latency) {
      md << "{";
      for (size_t g = 0; g < procedure.bounds.latency.size(); ++g)
        md << (g ? ", " : "") << procedure.bounds.latency[g];
      md << "} | " << fit.start.latency << " | " << fit.best.latency << " | ";
      md << "{";
      bool first = true;
      for (size_t g = 0; g < p.values.size(); ++g) {
        if (p.objective[g] > fit.threshold) continue;
        md << (first ? "" : ", ") << FormatExact(p.values[g]);
        first = false;
      }
      md << "}";
    } else {
      const FitBound& b = procedure.bounds.continuous[k];
      md << "[" << FormatExact(b.lower) << ", " << FormatExact(b.upper) << "] | "
         << FormatValue(static_cast<int>(k), fit.start.x[k]) << " | "
         << FormatValue(static_cast<int>(k), fit.best.x[k]) << " | ["
         << FormatValue(static_cast<int>(k), p.identified_min) << ", "
         << FormatValue(static_cast<int>(k), p.identified_max) << "]";
    }
    md << " | " << p.verdict << " | " << p.slice_verdict << " |\n";
  }
  md << "\nJ: " << FormatFixed(fit.at_start.objective, 4) << " at the previous hand-picked values, "
     << FormatFixed(fit.at_best.objective, 4) << " at the fit as the scenario files hold it ("
     << FormatFixed(fit.best_unrounded, 4)
     << " before rounding to their decimals). Every other plant key keeps its value (supply, "
        "K_t, masses, rotor inertia, damping).\n\n";

  md << "## Residuals of the six fitted numbers\n\n| number | paper | before | fitted | "
        "log(fitted/paper) |\n"
        "|---|---|---|---|---|\n";
  for (size_t i = 0; i < kCellNames.size(); ++i) {
    auto show = [&](const FitEvaluation& e) {
      std::string s = FormatFixed(e.ours[i], 3);
      if (i < 3 && !e.settled[i]) s += " (never settled)";
      return s;
    };
    md << "| " << kCellNames[i] << " | " << FormatFixed(fit.target[i], 3) << " | "
       << show(fit.at_start) << " | " << show(fit.at_best) << " | "
       << FormatFixed(fit.at_best.log_ratio[i], 3) << " |\n";
  }
  md << "\n";

  md << "## Basins\n\nThe polished starts that ended within Δ of the best, grouped: two belong "
        "to one basin when J along the straight path between them (at a quarter, half and "
        "three quarters) never rises more than Δ above its higher end. "
     << fit.basins.size() << " basin(s):\n\n| basin | J |";
  for (int k = 0; k < kFitDimensions; ++k) md << " `" << Key(kFitEffects[k]) << "` |";
  md << " latencies of its starts | starts |\n|---|---|";
  for (int k = 0; k < kFitDimensions; ++k) md << "---|";
  md << "---|---|\n";
  for (size_t b = 0; b < fit.basins.size(); ++b) {
    const Basin& basin = fit.basins[b];
    md << "| " << b + 1 << " | " << FormatFixed(basin.at.objective, 4) << " |";
    for (int k = 0; k < kFitDimensions; ++k) md << " " << FormatValue(k, basin.point.x[k]) << " |";
    md << " ";
    for (size_t i = 0; i < basin.latencies.size(); ++i) md << (i ? ", " : "") << basin.latencies[i];
    md << " | " << basin.starts << " |\n";
  }
  md << "\n";

  md << "## Profiles\n\nAt each value of a parameter, J minimised over every other one (warm-"
        "started from the neighbouring value and from every basin): the *profile* (`J`). "
        "Beside it the *slice* (`slice`), J with the others frozen at the fit, which is what "
        "an identification reads when it does not re-optimise. Verdicts: *identified* (the "
        "profile leaves the Δ band on both sides inside the searched range), *bounded above "
        "only* / *bounded below only* (it stays inside the band up to one end of the searched "
        "range), *not identified* (the identified range holds the whole prior range), *flat* "
        "(inside the band over the whole searched range). The same profiles as a figure "
        "(`scripts/identification_figures.py`, run by `scripts/reproduce.sh`):\n\n"
        "![identification profiles](figures/identification-profiles.png)\n\n";
  for (size_t k = 0; k < fit.profiles.size(); ++k) {
    const Profile& p = fit.profiles[k];
    const double at = k < kFitDimensions ? fit.best.x[k] : fit.best.latency;
    const double top =
        std::min(2.0, std::max(1e-9, *std::max_element(p.objective.begin(), p.objective.end())));
    md << "### `" << p.key << "`: " << p.verdict << " (slice: " << p.slice_verdict << ")\n\n```\n";
    for (size_t i = 0; i < p.values.size(); ++i) {
      std::string v = FormatValue(static_cast<int>(k), p.values[i]);
      v.resize(std::max<size_t>(v.size(), 8), ' ');
      std::string jv = FormatFixed(p.objective[i], 3);
      jv.resize(std::max<size_t>(jv.size(), 8), ' ');
      std::string sv = "";
      for (size_t s = 0; s < p.slice_values.size(); ++s) {
        if (p.slice_values[s] == p.values[i]) sv = FormatFixed(p.slice[s], 3);
      }
      sv.resize(std::max<size_t>(sv.size(), 8), ' ');
      std::string bar = Bar(p.objective[i], top);
      bar.resize(24, ' ');
      md << v << " J " << jv << " " << bar << " slice " << sv
         << (p.values[i] == at ? " <- fit" : "")
         << (p.objective[i] <= fit.threshold ? " (within Δ)" : "") << "\n";
    }
    md << "```\n\n";
  }

  md << "## The evidence set\n\nEvery arm below explains the paper's six numbers within Δ: the "
        "fit, the other basins, and the arm found at each end of every identified range. The "
        "robustness campaign `campaigns/real-arm.json` draws its plants from the identified "
        "ranges; `campaigns/real-arm-prior.json` keeps the prior ranges.\n\n| arm | J |";
  for (int k = 0; k < kFitDimensions; ++k) md << " `" << Key(kFitEffects[k]) << "` |";
  md << " latency |\n|---|---|";
  for (int k = 0; k <= kFitDimensions; ++k) md << "---|";
  md << "\n";
  for (const EvidenceArm& a : fit.evidence) {
    md << "| " << a.label << " | " << FormatFixed(a.objective, 4) << " |";
    for (int k = 0; k < kFitDimensions; ++k) md << " " << FormatValue(k, a.point.x[k]) << " |";
    md << " " << a.point.latency << " |\n";
  }
  md << "\n";

  ReadingsMarkdown(md, fit);

  if (!prediction) {
    md << "The out-of-sample prediction was not run (--fit-only).\n";
    return md.str();
  }
  md << "## Out of sample\n\n"
     << OutOfSampleParams(procedure, *prediction)
     << "\n\n| controller | gains | J of the tuning "
        "|\n|---|---|---|\n";
  for (const auto& [name, gains] : prediction->tuned) {
    md << "| " << name << " | `" << gains.dump() << "` | "
       << FormatFixed(prediction->tuned_objective.at(name), 2) << " |\n";
  }
  md << "\nPer paper table, |log(ours/paper)| over its out-of-sample cells (the paper's RMSE is "
        "our "
        "rmse_10s, its IAE our iae_paper = √∫₀¹⁰e²dt):\n\n";
  SummaryTable(md, SummarizeTables(prediction->cells, paper));
  for (const char* e : {"exp1", "exp2", "exp3"}) {
    const PaperExperiment* p = paper.Find(e);
    if (p == nullptr) continue;
    md << "### " << e << " (Tables " << p->table_settling << "-" << p->table_errors << ")\n\n";
    CellsTable(md, prediction->cells, e);
  }
  if (!prediction->others.empty()) {
    md << "### Beside the paper's controllers\n\nRun on the fitted exp1-exp3 as well "
          "(`--controllers`); the paper has no row for them.\n\n";
    for (const char* e : {"exp1", "exp2", "exp3"}) {
      md << "#### " << e << "\n\n";
      CellsTable(md, prediction->others, e);
    }
  }
  md << "## The paper's claims on this profile\n\n"
     << Holding(prediction->claims) << " of " << prediction->claims.size() << " hold.\n\n";
  ClaimsTable(md, prediction->claims);

  BaselinesMarkdown(md, *prediction, paper);

  md << "## Sensitivity: exp2 and exp3 with steps of the paper's apparent size\n\n"
     << "The paper does not give exp2's steps; its own 10 s RMSEs and settling times suggest steps "
        "of about "
     << FormatExact(kPaperSizeSteps[0]) << "°, " << FormatExact(kPaperSizeSteps[1]) << "° and "
     << FormatExact(kPaperSizeSteps[2])
     << "° on q1-q3 (a slew-limited step of e0 adds about e0³/(3·18) "
        "deg²·s to ∫e²). Here the first two steps of exp2 and exp3 (the ones inside the 10 s "
        "window) "
        "are resized to that, in our directions; the later steps, and the scenarios themselves, "
        "are "
        "unchanged.\n\n";
  SummaryTable(md, SummarizeTables(prediction->paper_steps, paper));
  md << "Claims with these steps: " << Holding(prediction->claims_paper_steps) << " of "
     << prediction->claims_paper_steps.size() << " hold.\n\n";
  ClaimsTable(md, prediction->claims_paper_steps);
  return md.str();
}

}  // namespace eodbench
