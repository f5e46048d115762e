#include "bench/campaign/summary.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "bench/io/format.h"
#include "bench/metrics/metrics_json.h"
#include "bench/runner/provenance.h"
#include "bench/version.h"

namespace eodbench {
namespace {

using nlohmann::json;

long long RunIndex(const Campaign& c, long long sample, std::size_t scenario,
                   std::size_t controller) {
  return (sample * static_cast<long long>(c.scenarios.size()) + static_cast<long long>(scenario)) *
             static_cast<long long>(c.controllers.size()) +
         static_cast<long long>(controller);
}

// The comparable score of a run: its score if it finished without failing, else infinity.
double Comparable(const RunRow& row, Metric metric) {
  if (row.status != RowStatus::kOk || row.failed) return std::numeric_limits<double>::infinity();
  return SumOverJoints(row, metric).value_or(std::numeric_limits<double>::infinity());
}

json DistributionalJson(const Distributional& d) {
  return {{"n", d.n},   {"mean", d.mean}, {"std", d.std},     {"median", d.median},
          {"p5", d.p5}, {"p95", d.p95},   {"worst", d.worst}, {"cvar95", d.cvar95}};
}

json ShareJson(const Share& s) {
  return {{"n", s.n}, {"k", s.k}, {"share", s.share}, {"low", s.low}, {"high", s.high}};
}

std::string F(double v, int digits = 3) { return FormatFixed(v, digits); }

constexpr const char* kPairedLegend =
    "Paired differences A − B of each metric summed over the joints, over the samples where "
    "both runs finished with a value (negative: A lower, i.e. better): the mean with its "
    "percentile-bootstrap 95 % interval, the Wilcoxon signed-rank and sign tests' two-sided "
    "p-values (≈: the signed-rank test's normal approximation) with their Holm-corrected "
    "values over every pair × metric of this scenario in brackets, Cohen's d_z (mean / sd of "
    "the differences), the matched-pairs rank-biserial correlation, and the pairs a paired "
    "t-test would need for 80 % power at this d_z.";
json CriterionJson(const FailureCriterion& c) {
  if (c.kind == FailureCriterion::Kind::kJoint) {
    return {{"kind", "joint"}, {"joint_limit_cycle_deg", kLimitCycleFailure}};
  }
  return {{"kind", "tool"}, {"tool_limit_cycle_mm", c.tool_limit_cycle_mm}};
}

// The failure rule in words, for the summary's preamble.
std::string CriterionText(const FailureCriterion& c) {
  const std::string cycle =
      c.kind == FailureCriterion::Kind::kJoint
          ? "a joint limit-cycled above " + FormatExact(kLimitCycleFailure) + "° peak to peak"
          : "the tool limit-cycled above " + FormatExact(c.tool_limit_cycle_mm) +
                " mm peak to peak";
  return "Failure (criterion \"" + std::string(FailureCriterionName(c.kind)) +
         "\"): the run diverged, or a joint never settled, or " + cycle + ".";
}

}  // namespace

BootstrapSettings SummaryBootstrap(const Campaign& campaign) {
  return {static_cast<std::uint64_t>(campaign.seed), kBootstrapResamples};
}

CampaignSummary Summarize(const Campaign& campaign, const std::function<RunRow(long long)>& row) {
  CampaignSummary summary;
  const std::size_t metric_count = RunRowMetrics().size();
  const std::vector<ComparedMetric> compared = SummaryComparedMetrics(campaign.score);
  const std::size_t tool_count = RunRowToolMetrics().size();
  for (std::size_t s = 0; s < campaign.scenarios.size(); ++s) {
    // Per sample and controller: valid, and the comparable score (for the pairs).
    std::vector<std::vector<double>> comparable(campaign.controllers.size());
    std::vector<std::vector<char>> valid(campaign.controllers.size());
    // The score of a finished run, NaN for the others.
    std::vector<std::vector<double>> finished(campaign.controllers.size());
    // Per controller, compared metric and sample: its value summed over the joints, NaN unless
    // the run finished with one.
    std::vector<std::vector<std::vector<double>>> paired(
        campaign.controllers.size(), std::vector<std::vector<double>>(compared.size()));
    for (std::size_t c = 0; c < campaign.controllers.size(); ++c) {
      CampaignCell cell;
      cell.scenario = s;
      cell.controller = c;
      std::vector<double> score;
      std::vector<std::array<std::vector<double>, kJoints>> values(metric_count);
      std::vector<std::vector<double>> tool_values(tool_count);
      for (long long i = 0; i < campaign.samples; ++i) {
        const RunRow r = row(RunIndex(campaign, i, s, c));
        ++cell.runs;
        valid[c].push_back(r.status != RowStatus::kInvalid);
        comparable[c].push_back(Comparable(r, campaign.score));
        finished[c].push_back(std::numeric_limits<double>::quiet_NaN());
        for (std::size_t m = 0; m < compared.size(); ++m) {
          const std::optional<double> v =
              r.status == RowStatus::kOk ? SumOverJoints(r, compared[m].metric) : std::nullopt;
          paired[c][m].push_back(v.value_or(std::numeric_limits<double>::quiet_NaN()));
        }
        if (r.status == RowStatus::kInvalid) {
          ++cell.invalid;
          continue;
        }
        if (r.status == RowStatus::kDiverged) ++cell.diverged;
        if (r.status == RowStatus::kDiverged || r.failed) ++cell.failures;
        if (r.status != RowStatus::kOk) continue;
        if (const std::optional<double> v = SumOverJoints(r, campaign.score)) {
          score.push_back(*v);
          finished[c].back() = *v;
        }
        for (std::size_t k = 0; k < metric_count; ++k) {
          for (int j = 0; j < kJoints; ++j) {
            if (r.metrics[k][j]) values[k][j].push_back(*r.metrics[k][j]);
          }
        }
        for (std::size_t k = 0; k < tool_count && k < r.tool.size(); ++k) {
          if (r.tool[k]) tool_values[k].push_back(*r.tool[k]);
        }
      }
      cell.failure_share = WilsonShare(static_cast<double>(cell.failures),
                                       static_cast<double>(cell.runs - cell.invalid));
      cell.score = Describe(score);
      cell.metrics.resize(metric_count);
      for (std::size_t k = 0; k < metric_count; ++k) {
        for (int j = 0; j < kJoints; ++j) cell.metrics[k][j] = Describe(values[k][j]);
      }
      for (std::size_t k = 0; k < tool_count; ++k) cell.tool.push_back(Describe(tool_values[k]));
      summary.cells.push_back(std::move(cell));
    }
    std::vector<PairedComparison> comparisons =
        CompareControllers(paired, compared, SummaryBootstrap(campaign));
    std::size_t next = 0;
    for (std::size_t a = 0; a < campaign.controllers.size(); ++a) {
      for (std::size_t b = a + 1; b < campaign.controllers.size(); ++b) {
        double wins = 0.0, n = 0.0, finished_wins = 0.0, finished_n = 0.0;
        for (long long i = 0; i < campaign.samples; ++i) {
          if (!valid[a][i] || !valid[b][i]) continue;
          n += 1.0;
          const double x = comparable[a][i], y = comparable[b][i];
          wins += x < y ? 1.0 : (x == y ? 0.5 : 0.0);
          const double fx = finished[a][i], fy = finished[b][i];
          if (std::isnan(fx) || std::isnan(fy)) continue;
          finished_n += 1.0;
          finished_wins += fx < fy ? 1.0 : (fx == fy ? 0.5 : 0.0);
        }
        summary.pairs.push_back({s, a, b, WilsonShare(wins, n),
                                 WilsonShare(finished_wins, finished_n),
                                 std::move(comparisons[next++].blocks)});
      }
    }
  }
  return summary;
}

json SummaryJson(const Campaign& campaign, const CampaignSummary& summary) {
  json out;
  out["campaign"] = {
      // The file's name, not its path as typed: a sweep, a merge (which reads the path from
      // campaign.json) and a resume with another spelling of the path write the same bytes.
      {"file", std::filesystem::path(campaign.file).filename().string()},
      {"hash", campaign.hash},
      {"samples", campaign.samples},
      {"seed", campaign.seed},
      {"runs", campaign.Runs()},
      {"score", std::string(MetricKey(campaign.score))},
      {"criterion", CriterionJson(campaign.criterion)}};
  json scenarios = json::array(), controllers = json::array(), vary = json::array();
  for (const CampaignScenario& s : campaign.scenarios) scenarios.push_back(s.name);
  for (const CampaignController& c : campaign.controllers) controllers.push_back(c.label);
  for (const VariedField& f : campaign.vary) vary.push_back(f.pointer);
  out["scenarios"] = scenarios;
  out["controllers"] = controllers;
  out["vary"] = vary;
  json cells = json::array();
  for (const CampaignCell& cell : summary.cells) {
    json metrics = json::object();
    for (std::size_t k = 0; k < cell.metrics.size(); ++k) {
      for (int j = 0; j < kJoints; ++j) {
        metrics[std::string(MetricKey(RunRowMetrics()[k])) + "_q" + std::to_string(j + 1)] =
            DistributionalJson(cell.metrics[k][j]);
      }
    }
    for (std::size_t k = 0; k < cell.tool.size(); ++k) {
      metrics[std::string(MetricKey(RunRowToolMetrics()[k]))] = DistributionalJson(cell.tool[k]);
    }
    cells.push_back({{"scenario", campaign.scenarios[cell.scenario].name},
                     {"controller", campaign.controllers[cell.controller].label},
                     {"runs", cell.runs},
                     {"invalid", cell.invalid},
                     {"diverged", cell.diverged},
                     {"failures", cell.failures},
                     {"failure_share", ShareJson(cell.failure_share)},
                     {"score", DistributionalJson(cell.score)},
                     {"metrics", metrics}});
  }
  out["cells"] = cells;
  json pairs = json::array();
  for (const CampaignPair& p : summary.pairs) {
    const std::string& a = campaign.controllers[p.a].label;
    const std::string& b = campaign.controllers[p.b].label;
    json paired = json::array();
    for (const PairedBlock& block : p.paired) paired.push_back(PairedBlockJson(block, a, b));
    pairs.push_back({{"scenario", campaign.scenarios[p.scenario].name},
                     {"a", a},
                     {"b", b},
                     {"a_beats_b", ShareJson(p.a_beats_b)},
                     {"a_beats_b_finished", ShareJson(p.a_beats_b_finished)},
                     {"paired", paired}});
  }
  out["pairs"] = pairs;
  const BootstrapSettings bootstrap = SummaryBootstrap(campaign);
  out["paired_settings"] = {{"bootstrap_seed", bootstrap.seed},
                            {"bootstrap_resamples", bootstrap.resamples},
                            {"confidence", 0.95},
                            {"family", "every pair x metric of the scenario"}};
  // The unit of every metric key in the file: the cells' `<key>_q1..3` and tool keys; the score
  // and the paired metrics are among the joint keys.
  std::vector<Metric> keys(RunRowMetrics().begin(), RunRowMetrics().end());
  keys.insert(keys.end(), RunRowToolMetrics().begin(), RunRowToolMetrics().end());
  out["metrics"] = MetricUnitsJson(keys);
  out["provenance"] = ProvenanceJson(campaign.inputs);
  return out;
}

std::string SummaryMarkdown(const Campaign& campaign, const CampaignSummary& summary) {
  std::ostringstream md;
  const auto count = [](long long n, const char* noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
  };
  md << "# Campaign summary: " << std::filesystem::path(campaign.file).filename().string() << "\n\n"
     << "Generated by `eodbench sweep`; do not edit by hand. " << count(campaign.samples, "sample")
     << " × " << count(static_cast<long long>(campaign.scenarios.size()), "scenario") << " × "
     << count(static_cast<long long>(campaign.controllers.size()), "controller") << " = "
     << count(campaign.Runs(), "run") << ", seed " << campaign.seed
     << ". Score: " << MetricKey(campaign.score)
     << " summed over the three joints (lower is better). " << CriterionText(campaign.criterion)
     << " CVaR95: the mean of the worst 5 % of the runs. campaigns/README.md defines every "
        "figure.\n\n";
  if (!campaign.description.empty()) md << campaign.description << "\n\n";
  md << "Made by eodbench " << kVersion << " (git " << kGitDescribe << "); the digests of what it "
     << "read (campaign, scenarios, model files, plugins) are in summary.json (`provenance`).\n\n";
  for (std::size_t s = 0; s < campaign.scenarios.size(); ++s) {
    md << "## " << campaign.scenarios[s].name << "\n\n"
       << "| controller | failure share [95 % interval] | score n | mean | p5 | median | p95 | "
          "worst | CVaR95 | steady RMSE q1/q2/q3 (median) | limit cycle q1/q2/q3 (p95) | "
          "tool limit cycle, mm (p95) |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    const std::size_t steady = RunRowColumn(Metric::kSteadyRmse);
    const std::size_t cycle = RunRowColumn(Metric::kLimitCycle);
    const std::size_t tool_cycle = RunRowToolColumn(Metric::kToolLimitCycle);
    for (const CampaignCell& cell : summary.cells) {
      if (cell.scenario != s) continue;
      md << "| " << campaign.controllers[cell.controller].label << " | "
         << F(cell.failure_share.share) << " [" << F(cell.failure_share.low) << ", "
         << F(cell.failure_share.high) << "]";
      md << " | " << FormatExact(cell.score.n);
      if (cell.score.n == 0) {
        md << " | — | — | — | — | — | —";
      } else {
        md << " | " << F(cell.score.mean) << " | " << F(cell.score.p5) << " | "
           << F(cell.score.median) << " | " << F(cell.score.p95) << " | " << F(cell.score.worst)
           << " | " << F(cell.score.cvar95);
      }
      for (const auto& [k, pick] : {std::pair{steady, 0}, std::pair{cycle, 1}}) {
        md << " | ";
        for (int j = 0; j < kJoints; ++j) {
          const Distributional& d = cell.metrics[k][j];
          md << (j ? " / " : "") << (d.n == 0 ? "—" : F(pick == 0 ? d.median : d.p95));
        }
      }
      const Distributional& tool = cell.tool[tool_cycle];
      md << " | " << (tool.n == 0 ? "—" : F(tool.p95)) << " |\n";
    }
    md << "\nPaired comparisons on the same samples: the share of samples where the first "
          "beats the second (a failure loses to a run that did not fail; two failures count "
          "half), and the same on the score alone over the samples where both runs finished, "
          "failed or not.\n\n| pair | share [95 % interval] | samples | on the score alone "
          "[95 % interval] | samples |\n|---|---|---|---|---|\n";
    for (const CampaignPair& p : summary.pairs) {
      if (p.scenario != s) continue;
      md << "| " << campaign.controllers[p.a].label << " beats " << campaign.controllers[p.b].label
         << " | " << F(p.a_beats_b.share) << " [" << F(p.a_beats_b.low) << ", "
         << F(p.a_beats_b.high) << "] | " << FormatExact(p.a_beats_b.n) << " | ";
      if (p.a_beats_b_finished.n == 0) {
        md << "— | 0 |\n";
      } else {
        md << F(p.a_beats_b_finished.share) << " [" << F(p.a_beats_b_finished.low) << ", "
           << F(p.a_beats_b_finished.high) << "] | " << FormatExact(p.a_beats_b_finished.n)
           << " |\n";
      }
    }
    md << "\n";
    std::vector<PairedComparison> comparisons;
    for (const CampaignPair& p : summary.pairs) {
      if (p.scenario == s) comparisons.push_back({p.a, p.b, p.paired});
    }
    if (comparisons.empty()) continue;  // one controller: nothing to pair
    std::vector<std::string> labels;
    for (const CampaignController& c : campaign.controllers) labels.push_back(c.label);
    md << kPairedLegend << "\n\n" << PairedMarkdown(comparisons, labels) << "\n";
  }
  return md.str();
}

}  // namespace eodbench
