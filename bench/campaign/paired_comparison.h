#ifndef EODBENCH_BENCH_CAMPAIGN_PAIRED_COMPARISON_H_
#define EODBENCH_BENCH_CAMPAIGN_PAIRED_COMPARISON_H_

// The paired comparisons of one scenario's controllers, metric by metric, as a campaign
// summary (summary.h) and `eodbench compare` show them: for each pair (A, B) and metric, the
// statistics of paired.h on d = A − B over the samples where both runs finished (ok) with a
// value, their p-values Holm-corrected over every pair × metric of the scenario, and one
// sentence in plain words. campaigns/README.md, "The statistics", defines the keys.

#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>
#include <vector>

#include "bench/campaign/paired.h"
#include "bench/metrics/metric_table.h"

namespace eodbench {

// What is compared: a metric summed over the three joints, and whether it is the campaign's
// score (then shown as "score (IAE)").
struct ComparedMetric {
  Metric metric = Metric::kIae;
  bool score = false;
};

// The summary's metrics: the score, then iae, rmse, steady_rmse and limit_cycle, each once
// (the score's own metric is not repeated).
std::vector<ComparedMetric> SummaryComparedMetrics(Metric score);

struct PairedBlock {
  ComparedMetric metric;
  PairedStatistics stats;
  double wilcoxon_p_holm = 0.0;  // Holm over the scenario's family; NaN if wilcoxon.p is
  double sign_p_holm = 0.0;
};

struct PairedComparison {
  std::size_t a = 0;  // controller indices, a < b
  std::size_t b = 0;
  std::vector<PairedBlock> blocks;  // one per compared metric, in their order
};

// values[c][m][i]: controller c's metric m (of `metrics`) on sample i, summed over the joints;
// NaN when that run did not finish (ok) or has no value. Every controller has the same samples
// in the same order. Returns the pairs a < b in order, with Holm over all their blocks.
std::vector<PairedComparison> CompareControllers(
    const std::vector<std::vector<std::vector<double>>>& values,
    std::span<const ComparedMetric> metrics, const BootstrapSettings& settings);

// The block as JSON: {"metric", "score", "unit", "n", "mean_diff", "ci_low", "ci_high",
// "wilcoxon": {...}, "sign": {...}, "cohen_dz", "rank_biserial", "pairs_for_80_power",
// "sentence"}, undefined figures null.
nlohmann::json PairedBlockJson(const PairedBlock& block, const std::string& a,
                               const std::string& b);

// "PID's IAE is lower than ABFTSMC's by 1.66 deg·s (95 % interval 0.5–2.82) on 40 samples,
// p = 0.011 after correction" when the bootstrap interval excludes 0, with ": not significant
// at 0.05, too few samples to be sure" added when the Holm-corrected Wilcoxon p is not below
// 0.05 (or undefined), and a neutral sentence when the interval includes 0.
std::string PairedSentence(const PairedBlock& block, const std::string& a, const std::string& b);

// The Markdown table of one scenario's comparisons (a header line, then one row per pair ×
// metric), followed by the sentences as a list; `labels` names the controllers.
std::string PairedMarkdown(const std::vector<PairedComparison>& pairs,
                           const std::vector<std::string>& labels);

// A p-value in tables and sentences: three decimals, or two significant digits below 0.001.
std::string FormatP(double p);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CAMPAIGN_PAIRED_COMPARISON_H_
