#ifndef EODBENCH_BENCH_METRICS_METRIC_TABLE_H_
#define EODBENCH_BENCH_METRICS_METRIC_TABLE_H_

// Every per-joint figure of merit, described once: its key, unit, how it is read from a
// joint's metrics, and what it may be used for. metrics.h defines how each is computed;
// the reports, runs.csv, the thresholds, the claims, campaigns and the sensitivity study all
// name metrics through this table, and a string becomes a Metric only here, at the edge.
//
// Adding a metric: compute it in metrics.h, then add one enumerator and one row of the table
// in metric_table.cc (the row's position is its column in runs.csv).

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bench/metrics/metrics.h"

namespace eodbench {

// In the table's order, which is the column order of runs.csv.
enum class Metric {
  kRmse,                   // whole run (eq. 49)
  kIae,                    // whole run (eq. 49)
  kRmse10s,                // over the paper's apparent 10 s window
  kIaePaper,               // sqrt(∫ e² dt) over that window: the paper's apparent IAE
  kSettlingTime,           // mean over the measured segments; none: one never settled
  kSteadyRmse,             // after the transients; none: no steady window
  kLimitCycle,             // peak to peak over each segment's last 2 s, the largest segment's
  kMaxErrorAfterSettling,  // none: no segment entered its band
  kEffort,                 // none: no voltages recorded
  kSaturationFraction,     // none: no voltages recorded
  kChattering,             // none: no voltages recorded
  kPeakDeviation,          // the largest over the joint's pulses (0 without pulses)
  kRecoveryTime,           // the slowest over the joint's pulses (0 without pulses);
                           //   none: some pulse was never recovered from
};

struct MetricInfo {
  Metric metric = Metric::kRmse;
  std::string_view key;   // in JSON, runs.csv, thresholds, claims' evidence: "rmse_10s"
  std::string_view name;  // in Markdown tables: "RMSE₁₀"
  std::string_view unit;  // "deg", "s", ...
  // The value of one joint; none as the enumerator's comment says.
  std::optional<double> (*value)(const JointMetrics& joint) = nullptr;
  bool lower_is_better = true;
  // A key of each joint's JSON (metrics_json.h) and a column of runs.csv. The pulse summaries
  // are not: the joint's JSON lists its pulses instead.
  bool joint_key = true;
  bool gated = false;           // the regression thresholds bound it (MakeThresholds)
  bool campaign_score = false;  // a campaign's "score" may name it (summed over the joints)
};

// Every metric, in enum order.
std::span<const MetricInfo> Metrics();
const MetricInfo& MetricInfoOf(Metric metric);
std::string_view MetricKey(Metric metric);
std::optional<double> MetricValue(Metric metric, const JointMetrics& joint);

// The metrics whose `flag` is set, in table order.
std::vector<Metric> MetricsWith(bool MetricInfo::*flag);

// The metric whose key is `key`, or none.
std::optional<Metric> FindMetric(std::string_view key);

// The metric whose key is `key` among those whose `flag` is set (every metric if `flag` is
// null). @throws std::invalid_argument otherwise, with the message
//   expected one of rmse, iae, ..., got "<key>"
Metric MetricFromKey(std::string_view key, bool MetricInfo::*flag = nullptr);

// Whether `a` is strictly better than `b` on `metric`; a value that is none is worse than
// any number, and two that are none are equal.
bool MetricBetter(Metric metric, const std::optional<double>& a, const std::optional<double>& b);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_METRICS_METRIC_TABLE_H_
