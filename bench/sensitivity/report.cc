#include "bench/sensitivity/report.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "bench/io/format.h"

namespace eodbench {
namespace {

constexpr double kNoMove = 1e-3;     // a relative change below 0.1 % is "no change"
constexpr size_t kMaxListed = 4;     // ranking changes listed per effect in the findings
constexpr double kSeparates = 1.2;   // a spread below this everywhere: the metric does not separate

bool Finite(double v) { return std::isfinite(v); }

nlohmann::json Value(double v) { return Finite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string Number(double v, HeadlineMetric metric) {
  if (!Finite(v)) return metric == HeadlineMetric::kSettlingTime ? "never" : "–";
  return FormatSignificant(v, 3);
}

std::string WithUnit(double v, HeadlineMetric metric) {
  const std::string n = Number(v, metric);
  return Finite(v) ? n + " " + std::string(HeadlineMetricUnit(metric)) : n;
}

std::string Level(const EffectEntry& effect, double value) {
  if (effect.unit.empty()) return FormatExact(value);
  const std::string unit = effect.unit == "samples" && value == 1.0 ? "sample" : std::string(effect.unit);
  return FormatExact(value) + " " + unit;
}

// The change against the baseline: relative, or absolute (with the unit) when the baseline is
// below the metric's floor, where a ratio would only magnify nothing.
std::string Change(double v, double v0, HeadlineMetric metric) {
  if (Finite(v0) && !Finite(v)) return "none";
  if (!Finite(v0) && Finite(v)) return "new";
  if (!Finite(v0)) return "";
  if (v0 < MetricFloor(metric)) {
    if (v == v0) return "";
    return (v > v0 ? "+" : "") + FormatSignificant(v - v0, 2) + " " + std::string(HeadlineMetricUnit(metric));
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
  HeadlineMetric metric;
};
std::vector<Cell> Cells(const Study& study) {
  std::vector<Cell> cells;
  for (size_t s = 0; s < study.scenarios.size(); ++s) {
    for (HeadlineMetric m : HeadlineMetrics(study.kinds[s])) cells.push_back({s, m});
  }
  return cells;
}

struct Move {
  double rel = -1.0;
  size_t plant = 0, scenario = 0, controller = 0;
  HeadlineMetric metric = HeadlineMetric::kRmse10s;
};

// The largest relative move of a finite headline metric under effect `e` (either end).
Move LargestMove(const Study& study, size_t e) {
  Move best;
  for (bool high : {false, true}) {
    const size_t p = study.PlantOf(e, high);
    for (const Cell& cell : Cells(study)) {
      for (size_t c = 0; c < study.controllers.size(); ++c) {
        const double v0 = Headline(study.Run(0, cell.scenario, c), cell.metric);
        const double v = Headline(study.Run(p, cell.scenario, c), cell.metric);
        if (!Finite(v0) || !Finite(v)) continue;
        const double floor = MetricFloor(cell.metric);
        const double rel = std::fabs(std::max(v, floor) / std::max(v0, floor) - 1.0);
        if (rel > best.rel) best = {rel, p, cell.scenario, c, cell.metric};
      }
    }
  }
  return best;
}

std::string MoveSentence(const Study& study, const Move& m) {
  const StudyPlant& plant = study.plants[m.plant];
  const EffectEntry& effect = EffectInfo(study.effects[plant.effect].effect);
  const RunScore& base = study.Run(0, m.scenario, m.controller);
  const RunScore& run = study.Run(m.plant, m.scenario, m.controller);
  const double v0 = Headline(base, m.metric), v = Headline(run, m.metric);
  // The joint that moved most, for the detail.
  int joint = 0;
  double largest = -1.0;
  for (int j = 0; j < kJoints; ++j) {
    const double a = JointValue(base.joints[j], m.metric), b = JointValue(run.joints[j], m.metric);
    if (Finite(a) && Finite(b) && std::fabs(b - a) > largest) {
      largest = std::fabs(b - a);
      joint = j;
    }
  }
  return std::string("`") + std::string(effect.key) + "` at " + Level(effect, plant.value) +
         (v > v0 ? " raises " : " lowers ") + study.controllers[m.controller] + "'s " +
         std::string(HeadlineMetricKey(m.metric)) + " on " + study.scenarios[m.scenario] +
         " from " + WithUnit(v0, m.metric) + " to " + WithUnit(v, m.metric) +
         " (mean of the joints, " + Change(v, v0, m.metric) + "; on q" + std::to_string(joint + 1) + " " +
         WithUnit(JointValue(base.joints[joint], m.metric), m.metric) + " → " +
         WithUnit(JointValue(run.joints[joint], m.metric), m.metric) + ")";
}

// The best changes when none of the baseline's best (ties included) is among the best now.
bool BestChanged(const Ranking& base, const Ranking& now) {
  for (size_t c : base.best) {
    if (std::find(now.best.begin(), now.best.end(), c) != now.best.end()) return false;
  }
  return true;
}

}  // namespace

std::vector<std::string> StudyFindings(const Study& study) {
  std::vector<std::string> findings;
  const std::vector<Cell> cells = Cells(study);
  std::vector<std::string> unmoved;
  for (size_t e = 0; e < study.effects.size(); ++e) {
    const EffectEntry& effect = EffectInfo(study.effects[e].effect);
    const Move move = LargestMove(study, e);
    // Runs that lose (or gain) a value: a joint that no longer settles, a diverged run.
    std::vector<std::string> lost;
    std::vector<std::string> ranking;
    size_t ranking_total = 0, flips = 0;
    for (bool high : {false, true}) {
      const size_t p = study.PlantOf(e, high);
      const double level = study.plants[p].value;
      for (const Cell& cell : cells) {
        const Ranking base = RankControllers(study, 0, cell.scenario, cell.metric);
        const Ranking now = RankControllers(study, p, cell.scenario, cell.metric);
        for (size_t c = 0; c < study.controllers.size(); ++c) {
          if (Finite(base.values[c]) != Finite(now.values[c])) {
            lost.push_back(study.controllers[c] + (Finite(now.values[c]) ? " gains a " : " loses its ") +
                           std::string(HeadlineMetricKey(cell.metric)) + " on " +
                           study.scenarios[cell.scenario] + " at " + Level(effect, level));
          }
        }
        flips += Flips(base, now).size();
        if (BestChanged(base, now)) {
          ++ranking_total;
          if (ranking.size() < kMaxListed) {
            ranking.push_back(study.scenarios[cell.scenario] + " " +
                              std::string(HeadlineMetricKey(cell.metric)) + " at " +
                              Level(effect, level) + ": " + Names(study, now.best) + " (baseline " +
                              Names(study, base.best) + ")");
          }
        }
      }
    }
    if (move.rel < kNoMove && lost.empty()) {
      unmoved.push_back("`" + std::string(effect.key) + "` (" + Level(effect, study.effects[e].low) +
                        " to " + Level(effect, study.effects[e].high) + ")");
      continue;
    }
    std::string s = move.rel >= kNoMove ? MoveSentence(study, move) + "." : 
                    "`" + std::string(effect.key) + "` moves no finite headline metric by 0.1 % or more.";
    if (!lost.empty()) {
      s += " " + std::to_string(lost.size()) + (lost.size() == 1 ? " run changes" : " runs change") +
           " kind: " + lost.front() + (lost.size() > 1 ? ", …" : "") + ".";
    }
    if (ranking_total == 0) {
      s += " The best controller stays the best everywhere";
    } else {
      s += " The best changes in " + std::to_string(ranking_total) + " of " +
           std::to_string(2 * cells.size()) + " scenario-metric cells (";
      for (size_t k = 0; k < ranking.size(); ++k) s += (k ? "; " : "") + ranking[k];
      s += ranking_total > ranking.size() ? "; …)" : ")";
    }
    s += "; " + std::to_string(flips) + (flips == 1 ? " pair" : " pairs") + " of controllers reverse order.";
    findings.push_back(s);
  }
  if (!unmoved.empty()) {
    std::string s = "No headline metric of any controller moves by 0.1 % or more with ";
    for (size_t k = 0; k < unmoved.size(); ++k) {
      s += (k == 0 ? "" : k + 1 == unmoved.size() ? " or " : ", ") + unmoved[k];
    }
    findings.push_back(s + ".");
  }
  // How far apart the controllers are, per suite: the baseline's largest spread, and the
  // effect that widens a cell's spread most against the baseline's.
  for (SectionKind kind : {SectionKind::kPaper, SectionKind::kPrecision}) {
    for (HeadlineMetric m : HeadlineMetrics(kind)) {
      double base_max = 0.0, widen = 0.0, overall = 0.0;
      std::string base_where, widen_what;
      bool any = false;
      for (const Cell& cell : cells) {
        if (study.kinds[cell.scenario] != kind || cell.metric != m) continue;
        any = true;
        const double b = RankControllers(study, 0, cell.scenario, m).spread;
        if (Finite(b) && b > base_max) {
          base_max = b;
          base_where = study.scenarios[cell.scenario];
        }
        for (size_t p = 1; p < study.plants.size(); ++p) {
          const double now = RankControllers(study, p, cell.scenario, m).spread;
          overall = std::max(overall, now);
          if (!Finite(b) || !Finite(now) || now / b <= widen) continue;
          widen = now / b;
          const EffectEntry& effect = EffectInfo(study.effects[study.plants[p].effect].effect);
          widen_what = "`" + std::string(effect.key) + "` at " + Level(effect, study.plants[p].value) +
                       " on " + study.scenarios[cell.scenario] + " (" + Spread(b) + " → " +
                       Spread(now) + ")";
        }
      }
      if (!any) continue;
      std::string s = std::string(kind == SectionKind::kPaper ? "Paper experiments" : "Precision suite") +
                      ", " + std::string(HeadlineMetricKey(m)) +
                      ": on the ideal plant the worst controller is at most " + Spread(base_max) +
                      "× the best" + (base_where.empty() ? "" : " (" + base_where + ")");
      if (!widen_what.empty()) {
        s += "; the effect that widens a spread most is " + widen_what + ", ×" + FormatFixed(widen, 2);
      }
      overall = std::max(overall, base_max);
      if (overall < kSeparates) {
        s += ". With every effect of the study the controllers stay within " + Spread(overall) +
             "× of each other on it: no single imperfection separates them there";
      }
      findings.push_back(s + ".");
    }
  }
  if (!study.failures.empty()) {
    findings.push_back(std::to_string(study.failures.size()) + " runs diverged (listed below).");
  }
  return findings;
}

nlohmann::json StudyJson(const Study& study) {
  nlohmann::json j;
  j["generated_by"] = "eodbench sensitivity";
  j["design"] = {
      {"rank_tolerance", kRankTolerance},
      {"headline", "mean over the three joints; lower is better"},
      {"metrics", {{"paper", nlohmann::json::array()}, {"precision", nlohmann::json::array()}}}};
  for (SectionKind kind : {SectionKind::kPaper, SectionKind::kPrecision}) {
    for (HeadlineMetric m : HeadlineMetrics(kind)) {
      j["design"]["metrics"][std::string(SectionKindName(kind))].push_back(HeadlineMetricKey(m));
    }
  }
  j["scenarios"] = nlohmann::json::array();
  for (size_t s = 0; s < study.scenarios.size(); ++s) {
    j["scenarios"].push_back({{"name", study.scenarios[s]}, {"kind", SectionKindName(study.kinds[s])}});
  }
  j["controllers"] = study.controllers;
  j["effects"] = nlohmann::json::array();
  for (const EffectLevels& e : study.effects) {
    const EffectEntry& effect = EffectInfo(e.effect);
    j["effects"].push_back({{"key", effect.key}, {"pointer", effect.Pointer()},
                            {"unit", effect.unit}, {"off", effect.off}, {"low", e.low},
                            {"high", e.high}, {"meaning", effect.meaning}});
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
      const std::vector<HeadlineMetric> metrics = HeadlineMetrics(study.kinds[s]);
      for (size_t c = 0; c < study.controllers.size(); ++c) {
        const RunScore& run = study.Run(p, s, c);
        nlohmann::json headline = nlohmann::json::object(), joints = nlohmann::json::array();
        for (HeadlineMetric m : metrics) headline[std::string(HeadlineMetricKey(m))] = Value(Headline(run, m));
        for (int q = 0; q < kJoints && run.ok; ++q) {
          nlohmann::json joint = nlohmann::json::object();
          for (HeadlineMetric m : metrics) {
            joint[std::string(HeadlineMetricKey(m))] = Value(JointValue(run.joints[q], m));
          }
          joints.push_back(joint);
        }
        controllers[study.controllers[c]] = {{"ok", run.ok}, {"headline", headline}, {"joints", joints}};
      }
      nlohmann::json rankings = nlohmann::json::object();
      for (HeadlineMetric m : metrics) {
        const Ranking r = RankControllers(study, p, s, m);
        nlohmann::json order = nlohmann::json::array(), best = nlohmann::json::array(),
                       flips = nlohmann::json::array();
        for (size_t c : r.order) order.push_back(study.controllers[c]);
        for (size_t c : r.best) best.push_back(study.controllers[c]);
        for (const Flip& f : Flips(RankControllers(study, 0, s, m), r)) {
          flips.push_back({study.controllers[f.better], study.controllers[f.worse]});
        }
        rankings[std::string(HeadlineMetricKey(m))] = {
            {"order", order}, {"best", best}, {"spread", Value(r.spread)}, {"flips", flips}};
      }
      scenarios[study.scenarios[s]] = {{"controllers", controllers}, {"rankings", rankings}};
    }
    j["results"].push_back({{"scenarios", scenarios}});
  }
  j["findings"] = StudyFindings(study);
  j["failures"] = study.failures;
  return j;
}

std::string StudyMarkdown(const Study& study) {
  const std::vector<Cell> cells = Cells(study);
  std::string md;
  md += "# Sensitivity: the real arm's imperfections one at a time\n\n";
  md += "Generated by `eodbench sensitivity` (do not edit; the design, the ranges and what the "
        "columns mean are in `bench/sensitivity/README.md`). Every scenario runs with every "
        "plant effect stripped (the baseline: the ideal plant, the scenario's own payload, "
        "knocks and grab), then with one effect alone at the low and at the high end of its "
        "plausible range. Each number is the mean over the three joints; lower is better. A "
        "controller is ranked ahead of another only when it is more than " +
        FormatFixed(100.0 * kRankTolerance, 0) +
        " % better; spread = worst / best of the controllers.\n\n";
  md += "## What it says\n\n";
  for (const std::string& f : StudyFindings(study)) md += "- " + f + "\n";
  md += "\n## Summary per effect\n\n";
  md += "| effect | meaning | level | best changes (cells) | reversed pairs | largest spread, paper | "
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
                std::string(HeadlineMetricKey(cell.metric)) + ")";
      }
    }
    return where;
  };
  md += "| baseline | the ideal plant | – | – | – | " + largest_spread(0, SectionKind::kPaper) + " | " +
        largest_spread(0, SectionKind::kPrecision) + " |\n";
  for (size_t e = 0; e < study.effects.size(); ++e) {
    const EffectEntry& effect = EffectInfo(study.effects[e].effect);
    for (bool high : {false, true}) {
      const size_t p = study.PlantOf(e, high);
      size_t changes = 0, flips = 0;
      for (const Cell& cell : cells) {
        const Ranking base = RankControllers(study, 0, cell.scenario, cell.metric);
        const Ranking now = RankControllers(study, p, cell.scenario, cell.metric);
        if (BestChanged(base, now)) ++changes;
        flips += Flips(base, now).size();
      }
      md += "| `" + std::string(effect.key) + "` | " + std::string(effect.meaning) + " | " +
            Level(effect, study.plants[p].value) + " | " + std::to_string(changes) + " of " +
            std::to_string(cells.size()) + " | " + std::to_string(flips) + " | " +
            largest_spread(p, SectionKind::kPaper) + " | " + largest_spread(p, SectionKind::kPrecision) + " |\n";
    }
  }

  std::string header = "| scenario | metric |";
  std::string rule = "|---|---|";
  for (const std::string& c : study.controllers) {
    header += " " + c + " |";
    rule += "---|";
  }
  md += "\n## Baseline: every effect stripped\n\n" + header + " best | spread |\n" + rule + "---|---|\n";
  for (const Cell& cell : cells) {
    const Ranking r = RankControllers(study, 0, cell.scenario, cell.metric);
    md += "| " + study.scenarios[cell.scenario] + " | " + std::string(HeadlineMetricKey(cell.metric)) +
          " (" + std::string(HeadlineMetricUnit(cell.metric)) + ") |";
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
        md += "| " + study.scenarios[cell.scenario] + " | " + std::string(HeadlineMetricKey(cell.metric)) +
              " | " + Level(effect, study.plants[p].value) + " |";
        for (size_t c = 0; c < r.values.size(); ++c) {
          const std::string change = Change(r.values[c], base.values[c], cell.metric);
          md += " " + Number(r.values[c], cell.metric) + (change.empty() ? "" : " (" + change + ")") + " |";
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
