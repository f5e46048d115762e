#include "bench/sensitivity/report.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "bench/io/format.h"
#include "bench/report/tables_markdown.h"

namespace eodbench {
namespace {

constexpr double kNoMove = 1e-3;    // a relative change below 0.1 % is "no change"
constexpr size_t kMaxListed = 4;    // ranking changes listed per effect in the findings
constexpr double kSeparates = 1.2;  // a spread below this everywhere: the metric does not separate

bool Finite(double v) { return std::isfinite(v); }

nlohmann::json Value(double v) { return Finite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string Number(double v, Metric metric) {
  if (!Finite(v)) return metric == Metric::kSettlingTime ? "never" : "–";
  return FormatSignificant(v, 3);
}

std::string WithUnit(double v, Metric metric) {
  const std::string n = Number(v, metric);
  return Finite(v) ? n + " " + std::string(MetricInfoOf(metric).unit) : n;
}

std::string Level(const EffectEntry& effect, double value) {
  if (effect.unit.empty()) return FormatExact(value);
  const std::string unit =
      effect.unit == "samples" && value == 1.0 ? "sample" : std::string(effect.unit);
  return FormatExact(value) + " " + unit;
}

// The change against the baseline: relative, or absolute (with the unit) when the baseline is
// below the metric's floor, where a ratio would only magnify nothing.
std::string Change(double v, double v0, Metric metric) {
  if (Finite(v0) && !Finite(v)) return "none";
  if (!Finite(v0) && Finite(v)) return "new";
  if (!Finite(v0)) return "";
  if (v0 < MetricFloor(metric)) {
    if (v == v0) return "";
    return (v > v0 ? "+" : "") + FormatSignificant(v - v0, 2) + " " +
           std::string(MetricInfoOf(metric).unit);
  }
  const double pct = 100.0 * (v / v0 - 1.0);
  std::string s = FormatFixed(pct, std::fabs(pct) < 10.0 ? 1 : 0);
  if (s == "-0.0") s = "0.0";
  return (pct > 0.0 && s != "0.0" ? "+" : "") + s + " %";
}

std::string Spread(double spread) { return Finite(spread) ? FormatFixed(spread, 2) : "∞"; }

std::string Names(const Study& study, const std::vector<size_t>& controllers) {
  std::string s;
  for (size_t c : controllers) s += (s.empty() ? "" : ", ") + study.controllers[c];
  return s;
}

std::string FlipText(const Study& study, const std::vector<Flip>& flips) {
  std::string s;
  for (const Flip& f : flips) {
    s += (s.empty() ? "" : "; ") + study.controllers[f.better] + " > " + study.controllers[f.worse];
  }
  return s;
}

// Every (scenario, metric) cell of the study.
struct Cell {
  size_t scenario;
  Metric metric;
};
std::vector<Cell> Cells(const Study& study) {
  std::vector<Cell> cells;
  for (size_t s = 0; s < study.scenarios.size(); ++s) {
    for (Metric m : HeadlineMetrics(study.kinds[s])) cells.push_back({s, m});
  }
  return cells;
}

// The largest relative move of a finite headline metric under effect `e` (either end).
std::optional<HeadlineMove> LargestMove(const Study& study, size_t e) {
  HeadlineMove best;
  best.relative = -1.0;
  for (bool high : {false, true}) {
    const size_t p = study.PlantOf(e, high);
    for (const Cell& cell : Cells(study)) {
      for (size_t c = 0; c < study.controllers.size(); ++c) {
        const double v0 = Headline(study.Run(0, cell.scenario, c), cell.metric);
        const double v = Headline(study.Run(p, cell.scenario, c), cell.metric);
        if (!Finite(v0) || !Finite(v)) continue;
        const double floor = MetricFloor(cell.metric);
        const double rel = std::fabs(std::max(v, floor) / std::max(v0, floor) - 1.0);
        if (rel > best.relative) best = {rel, p, cell.scenario, c, cell.metric, v0, v};
      }
    }
  }
  if (best.relative < kNoMove) return std::nullopt;
  // The joint that moved most, for the detail.
  const RunScore& base = study.Run(0, best.scenario, best.controller);
  const RunScore& run = study.Run(best.plant, best.scenario, best.controller);
  double largest = -1.0;
  for (int j = 0; j < kJoints; ++j) {
    const double a = JointValue(base.joints[j], best.metric),
                 b = JointValue(run.joints[j], best.metric);
    if (Finite(a) && Finite(b) && std::fabs(b - a) > largest) {
      largest = std::fabs(b - a);
      best.joint = j;
    }
  }
  best.joint_baseline = JointValue(base.joints[best.joint], best.metric);
  best.joint_value = JointValue(run.joints[best.joint], best.metric);
  return best;
}

// The best changes when none of the baseline's best (ties included) is among the best now.
bool BestChanged(const Ranking& base, const Ranking& now) {
  for (size_t c : base.best) {
    if (std::find(now.best.begin(), now.best.end(), c) != now.best.end()) return false;
  }
  return true;
}

// Plant `p` against the baseline, added to `changes`.
void ComparePlant(const Study& study, size_t p, PlantChanges& changes) {
  for (const Cell& cell : Cells(study)) {
    const Ranking base = RankControllers(study, 0, cell.scenario, cell.metric);
    const Ranking now = RankControllers(study, p, cell.scenario, cell.metric);
    for (size_t c = 0; c < study.controllers.size(); ++c) {
      if (Finite(base.values[c]) != Finite(now.values[c])) {
        changes.values.push_back({p, cell.scenario, c, cell.metric, Finite(now.values[c])});
      }
    }
    changes.flips += Flips(base, now).size();
    if (BestChanged(base, now))
      changes.best.push_back({p, cell.scenario, cell.metric, now.best, base.best});
    ++changes.cells;
  }
}

std::optional<SpreadFinding> SpreadOn(const Study& study, SectionKind kind, Metric m) {
  SpreadFinding f{.kind = kind, .metric = m};
  bool any = false;
  double widen = 0.0, overall = 0.0;
  for (const Cell& cell : Cells(study)) {
    if (study.kinds[cell.scenario] != kind || cell.metric != m) continue;
    any = true;
    const double b = RankControllers(study, 0, cell.scenario, m).spread;
    if (Finite(b) && b > f.baseline_spread) {
      f.baseline_spread = b;
      f.baseline_scenario = cell.scenario;
    }
    for (size_t p = 1; p < study.plants.size(); ++p) {
      const double now = RankControllers(study, p, cell.scenario, m).spread;
      overall = std::max(overall, now);
      if (!Finite(b) || !Finite(now) || now / b <= widen) continue;
      widen = now / b;
      f.widest = SpreadFinding::Widening{p, cell.scenario, b, now};
    }
  }
  if (!any) return std::nullopt;
  f.largest_spread = std::max(overall, f.baseline_spread);
  return f;
}

// "`backlash_deg` at 3 deg"
std::string EffectAt(const Study& study, size_t plant) {
  const EffectEntry& effect = EffectInfo(study.effects[study.plants[plant].effect].effect);
  return "`" + std::string(effect.key) + "` at " + Level(effect, study.plants[plant].value);
}

std::string Text(const Study& study, const HeadlineMove& m) {
  const std::string key(MetricKey(m.metric));
  return EffectAt(study, m.plant) + (m.value > m.baseline ? " raises " : " lowers ") +
         study.controllers[m.controller] + "'s " + key + " on " + study.scenarios[m.scenario] +
         " from " + WithUnit(m.baseline, m.metric) + " to " + WithUnit(m.value, m.metric) +
         " (mean of the joints, " + Change(m.value, m.baseline, m.metric) + "; on q" +
         std::to_string(m.joint + 1) + " " + WithUnit(m.joint_baseline, m.metric) + " → " +
         WithUnit(m.joint_value, m.metric) + ")";
}

std::string Text(const Study& study, const EffectFinding& f) {
  const EffectEntry& effect = EffectInfo(study.effects[f.effect].effect);
  const auto level = [&](size_t plant) { return Level(effect, study.plants[plant].value); };
  std::string s = f.move ? Text(study, *f.move) + "."
                         : "`" + std::string(effect.key) +
                               "` moves no finite headline metric by 0.1 % or more.";
  const std::vector<ValueChange>& values = f.changes.values;
  if (!values.empty()) {
    const ValueChange& v = values.front();
    s += " " + std::to_string(values.size()) +
         (values.size() == 1 ? " run changes" : " runs change") +
         " kind: " + study.controllers[v.controller] + (v.gains ? " gains a " : " loses its ") +
         std::string(MetricKey(v.metric)) + " on " + study.scenarios[v.scenario] + " at " +
         level(v.plant) + (values.size() > 1 ? ", …" : "") + ".";
  }
  const std::vector<BestChange>& best = f.changes.best;
  if (best.empty()) {
    s += " The best controller stays the best everywhere";
  } else {
    s += " The best changes in " + std::to_string(best.size()) + " of " +
         std::to_string(f.changes.cells) + " scenario-metric cells (";
    for (size_t k = 0; k < best.size() && k < kMaxListed; ++k) {
      const BestChange& b = best[k];
      s += std::string(k ? "; " : "") + study.scenarios[b.scenario] + " " +
           std::string(MetricKey(b.metric)) + " at " + level(b.plant) + ": " +
           Names(study, b.best) + " (baseline " + Names(study, b.baseline_best) + ")";
    }
    s += best.size() > kMaxListed ? "; …)" : ")";
  }
  const size_t flips = f.changes.flips;
  return s + "; " + std::to_string(flips) + (flips == 1 ? " pair" : " pairs") +
         " of controllers reverse order.";
}

std::string Text(const Study& study, const UnmovedFinding& f) {
  std::string s = "No headline metric of any controller moves by 0.1 % or more with ";
  for (size_t k = 0; k < f.effects.size(); ++k) {
    const EffectLevels& e = study.effects[f.effects[k]];
    s += std::string(k == 0                      ? ""
                     : k + 1 == f.effects.size() ? " or "
                                                 : ", ") +
         "`" + std::string(EffectInfo(e.effect).key) + "` (" + Level(EffectInfo(e.effect), e.low) +
         " to " + Level(EffectInfo(e.effect), e.high) + ")";
  }
  return s + ".";
}

std::string Text(const Study& study, const SpreadFinding& f) {
  std::string s =
      std::string(f.kind == SectionKind::kPaper ? "Paper experiments" : "Precision suite") + ", " +
      std::string(MetricKey(f.metric)) + ": on the ideal plant the worst controller is at most " +
      Spread(f.baseline_spread) + "× the best" +
      (f.baseline_scenario ? " (" + study.scenarios[*f.baseline_scenario] + ")" : "");
  if (f.widest) {
    const SpreadFinding::Widening& w = *f.widest;
    s += "; the effect that widens a spread most is " + EffectAt(study, w.plant) + " on " +
         study.scenarios[w.scenario] + " (" + Spread(w.baseline) + " → " + Spread(w.spread) +
         "), ×" + FormatFixed(w.spread / w.baseline, 2);
  }
  if (f.largest_spread < kSeparates) {
    s += ". With every effect of the study the controllers stay within " +
         Spread(f.largest_spread) +
         "× of each other on it: no single imperfection separates them there";
  }
  return s + ".";
}

std::string Text(const Study&, const DivergedFinding& f) {
  return std::to_string(f.runs) + " runs diverged (listed below).";
}

}  // namespace

std::vector<Finding> StudyFindings(const Study& study) {
  std::vector<Finding> findings;
  UnmovedFinding unmoved;
  for (size_t e = 0; e < study.effects.size(); ++e) {
    EffectFinding f{.effect = e, .move = LargestMove(study, e)};
    for (bool high : {false, true}) ComparePlant(study, study.PlantOf(e, high), f.changes);
    if (!f.move && f.changes.values.empty()) {
      unmoved.effects.push_back(e);
    } else {
      findings.push_back(std::move(f));
    }
  }
  if (!unmoved.effects.empty()) findings.push_back(std::move(unmoved));
  for (SectionKind kind : {SectionKind::kPaper, SectionKind::kPrecision}) {
    for (Metric m : HeadlineMetrics(kind)) {
      if (std::optional<SpreadFinding> f = SpreadOn(study, kind, m)) findings.push_back(*f);
    }
  }
  if (!study.failures.empty()) findings.push_back(DivergedFinding{study.failures.size()});
  return findings;
}

std::string FindingText(const Study& study, const Finding& finding) {
  return std::visit([&](const auto& f) { return Text(study, f); }, finding);
}

nlohmann::json StudyJson(const Study& study) {
  nlohmann::json j;
  j["generated_by"] = "eodbench sensitivity";
  j["design"] = {
      {"rank_tolerance", kRankTolerance},
      {"headline", "mean over the three joints; lower is better"},
      {"metrics", {{"paper", nlohmann::json::array()}, {"precision", nlohmann::json::array()}}}};
  for (SectionKind kind : {SectionKind::kPaper, SectionKind::kPrecision}) {
    for (Metric m : HeadlineMetrics(kind)) {
      j["design"]["metrics"][std::string(SectionKindName(kind))].push_back(MetricKey(m));
    }
  }
  j["scenarios"] = nlohmann::json::array();
  for (size_t s = 0; s < study.scenarios.size(); ++s) {
    j["scenarios"].push_back(
        {{"name", study.scenarios[s]}, {"kind", SectionKindName(study.kinds[s])}});
  }
  j["controllers"] = study.controllers;
  j["params"] = ParamsSourcesJson(study.controllers, study.params);
  j["effects"] = nlohmann::json::array();
  for (const EffectLevels& e : study.effects) {
    const EffectEntry& effect = EffectInfo(e.effect);
    j["effects"].push_back({{"key", effect.key},
                            {"pointer", effect.Pointer()},
                            {"unit", effect.unit},
                            {"off", effect.off},
                            {"low", e.low},
                            {"high", e.high},
                            {"meaning", effect.meaning}});
  }
  j["plants"] = nlohmann::json::array();
  j["results"] = nlohmann::json::array();
  for (size_t p = 0; p < study.plants.size(); ++p) {
    const StudyPlant& plant = study.plants[p];
    if (plant.effect < 0) {
      j["plants"].push_back({{"effect", nullptr}, {"end", nullptr}, {"value", nullptr}});
    } else {
      j["plants"].push_back({{"effect", EffectInfo(study.effects[plant.effect].effect).key},
                             {"end", plant.high ? "high" : "low"},
                             {"value", plant.value}});
    }
    nlohmann::json scenarios = nlohmann::json::object();
    for (size_t s = 0; s < study.scenarios.size(); ++s) {
      nlohmann::json controllers = nlohmann::json::object();
      const std::vector<Metric> metrics = HeadlineMetrics(study.kinds[s]);
      for (size_t c = 0; c < study.controllers.size(); ++c) {
        const RunScore& run = study.Run(p, s, c);
        nlohmann::json headline = nlohmann::json::object(), joints = nlohmann::json::array();
        for (Metric m : metrics) headline[std::string(MetricKey(m))] = Value(Headline(run, m));
        for (int q = 0; q < kJoints && run.ok; ++q) {
          nlohmann::json joint = nlohmann::json::object();
          for (Metric m : metrics) {
            joint[std::string(MetricKey(m))] = Value(JointValue(run.joints[q], m));
          }
          joints.push_back(joint);
        }
        controllers[study.controllers[c]] = {
            {"ok", run.ok}, {"headline", headline}, {"joints", joints}};
      }
      nlohmann::json rankings = nlohmann::json::object();
      for (Metric m : metrics) {
        const Ranking r = RankControllers(study, p, s, m);
        nlohmann::json order = nlohmann::json::array(), best = nlohmann::json::array(),
                       flips = nlohmann::json::array();
        for (size_t c : r.order) order.push_back(study.controllers[c]);
        for (size_t c : r.best) best.push_back(study.controllers[c]);
        for (const Flip& f : Flips(RankControllers(study, 0, s, m), r)) {
          flips.push_back({study.controllers[f.better], study.controllers[f.worse]});
        }
        rankings[std::string(MetricKey(m))] = {
            {"order", order}, {"best", best}, {"spread", Value(r.spread)}, {"flips", flips}};
      }
      scenarios[study.scenarios[s]] = {{"controllers", controllers}, {"rankings", rankings}};
    }
    j["results"].push_back({{"scenarios", scenarios}});
  }
  j["findings"] = nlohmann::json::array();
  for (const Finding& f : StudyFindings(study)) j["findings"].push_back(FindingText(study, f));
  j["failures"] = study.failures;
  return j;
}

std::string StudyMarkdown(const Study& study) {
  const std::vector<Cell> cells = Cells(study);
  std::string md;
  md += "# Sensitivity: the real arm's imperfections one at a time\n\n";
  md +=
      "Generated by `eodbench sensitivity` (do not edit; the design, the ranges and what the "
      "columns mean are in `bench/sensitivity/README.md`). Every scenario runs with every "
      "plant effect stripped (the baseline: the ideal plant, the scenario's own payload, "
      "knocks and grab), then with one effect alone at the low and at the high end of its "
      "prior range (what one would guess before any data). Each number is the mean over the three "
      "joints; lower is better. A "
      "controller is ranked ahead of another only when it is more than " +
      FormatFixed(100.0 * kRankTolerance, 0) +
      " % better; spread = worst / best of the controllers.\n\n";
  md += ParamsLineText(study.controllers, study.params);
  md += "## What it says\n\n";
  for (const Finding& f : StudyFindings(study)) md += "- " + FindingText(study, f) + "\n";
  md += "\n## Summary per effect\n\n";
  md +=
      "| effect | meaning | level | best changes (cells) | reversed pairs | largest spread, paper "
      "| "
      "largest spread, precision |\n|---|---|---|---|---|---|---|\n";
  auto largest_spread = [&](size_t p, SectionKind kind) {
    double largest = 0.0;
    std::string where = "–";
    for (const Cell& cell : cells) {
      if (study.kinds[cell.scenario] != kind) continue;
      const double s = RankControllers(study, p, cell.scenario, cell.metric).spread;
      if (s > largest || where == "–") {
        largest = s;
        where = Spread(s) + " (" + study.scenarios[cell.scenario] + ", " +
                std::string(MetricKey(cell.metric)) + ")";
      }
    }
    return where;
  };
  md += "| baseline | the ideal plant | – | – | – | " + largest_spread(0, SectionKind::kPaper) +
        " | " + largest_spread(0, SectionKind::kPrecision) + " |\n";
  for (size_t e = 0; e < study.effects.size(); ++e) {
    const EffectEntry& effect = EffectInfo(study.effects[e].effect);
    for (bool high : {false, true}) {
      const size_t p = study.PlantOf(e, high);
      PlantChanges changes;
      ComparePlant(study, p, changes);
      md += "| `" + std::string(effect.key) + "` | " + std::string(effect.meaning) + " | " +
            Level(effect, study.plants[p].value) + " | " + std::to_string(changes.best.size()) +
            " of " + std::to_string(changes.cells) + " | " + std::to_string(changes.flips) + " | " +
            largest_spread(p, SectionKind::kPaper) + " | " +
            largest_spread(p, SectionKind::kPrecision) + " |\n";
    }
  }

  std::string header = "| scenario | metric |";
  std::string rule = "|---|---|";
  for (const std::string& c : study.controllers) {
    header += " " + c + " |";
    rule += "---|";
  }
  md += "\n## Baseline: every effect stripped\n\n" + header + " best | spread |\n" + rule +
        "---|---|\n";
  for (const Cell& cell : cells) {
    const Ranking r = RankControllers(study, 0, cell.scenario, cell.metric);
    md += "| " + study.scenarios[cell.scenario] + " | " + std::string(MetricKey(cell.metric)) +
          " (" + std::string(MetricInfoOf(cell.metric).unit) + ") |";
    for (double v : r.values) md += " " + Number(v, cell.metric) + " |";
    md += " " + Names(study, r.best) + " | " + Spread(r.spread) + " |\n";
  }

  for (size_t e = 0; e < study.effects.size(); ++e) {
    const EffectEntry& effect = EffectInfo(study.effects[e].effect);
    md += "\n## `" + std::string(effect.key) + "`: " + std::string(effect.meaning) + "\n\n";
    md += "Off: " + Level(effect, effect.off) + "; levels " + Level(effect, study.effects[e].low) +
          " and " + Level(effect, study.effects[e].high) +
          ". Each cell: the value, and its change against the baseline (`none`: the metric has "
          "no value any more, e.g. a joint that never settles). Reversed: pairs `a > b` where a "
          "was clearly behind b on the baseline and is clearly ahead now.\n\n";
    md += "| scenario | metric | level |";
    for (const std::string& c : study.controllers) md += " " + c + " |";
    md += " best | spread | reversed |\n|---|---|---|" + rule.substr(9) + "---|---|---|\n";
    for (const Cell& cell : cells) {
      const Ranking base = RankControllers(study, 0, cell.scenario, cell.metric);
      for (bool high : {false, true}) {
        const size_t p = study.PlantOf(e, high);
        const Ranking r = RankControllers(study, p, cell.scenario, cell.metric);
        md += "| " + study.scenarios[cell.scenario] + " | " + std::string(MetricKey(cell.metric)) +
              " | " + Level(effect, study.plants[p].value) + " |";
        for (size_t c = 0; c < r.values.size(); ++c) {
          const std::string change = Change(r.values[c], base.values[c], cell.metric);
          md += " " + Number(r.values[c], cell.metric) +
                (change.empty() ? "" : " (" + change + ")") + " |";
        }
        const std::string flips = FlipText(study, Flips(base, r));
        md += " " + Names(study, r.best) + " | " + Spread(r.spread) + " | " +
              (flips.empty() ? "–" : flips) + " |\n";
      }
    }
  }
  if (!study.failures.empty()) {
    md += "\n## Diverged runs\n\n";
    for (const std::string& f : study.failures) md += "- " + f + "\n";
  }
  return md;
}

}  // namespace eodbench
