#ifndef EODBENCH_BENCH_METRICS_METRIC_TABLE_H_
#define EODBENCH_BENCH_METRICS_METRIC_TABLE_H_

// Every figure of merit, described once: its key, unit, scope, how it is read from a joint's
// (or the tool's) metrics, and what it may be used for. metrics.h and tool_metrics.h define
// how each is computed;
// the reports, runs.csv, the thresholds, the claims, campaigns and the sensitivity study all
// name metrics through this table, and a string becomes a Metric only here, at the edge.
//
// Adding a metric: compute it in metrics.h (or tool_metrics.h), then add one enumerator and one
// row of the table in metric_table.cc (the row's position is its column in runs.csv).
//
// Scope: a joint metric has a value per joint (three columns of runs.csv, `<key>_q1..3`); a
// tool metric has one value per run, at the gripper (one column, `<key>`).

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bench/metrics/metrics.h"
#include "bench/metrics/tool_metrics.h"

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
  kOvershoot,              // the worst measured segment's; none: every segment skipped
  kRiseTime,               // mean over the measured segments; none: one never reached 90 %
  kPeakTime,               // mean over the measured segments; none: every segment skipped
  // Tool scope: one value per run.
  kToolRmse,        // whole run
  kToolSteadyRmse,  // none: no steady interval shared by the three joints
  kToolLimitCycle,  // the largest tool segment's diameter
};

enum class MetricScope { kJoint, kTool };

struct MetricInfo {
  Metric metric = Metric::kRmse;
  std::string_view key;          // in JSON, runs.csv, thresholds, claims' evidence: "rmse_10s"
  std::string_view name;         // in Markdown tables: "RMSE₁₀"
  std::string_view unit;         // "deg", "s", ...
  std::string_view description;  // one line, for the files' "metrics" maps (docs/formats.md)
  MetricScope scope = MetricScope::kJoint;
  // kJoint: the value of one joint; none as the enumerator's comment says.
  std::optional<double> (*value)(const JointMetrics& joint) = nullptr;
  // kTool: the run's value.
  std::optional<double> (*tool_value)(const ToolMetrics& tool) = nullptr;
  bool lower_is_better = true;
  // A key of each joint's JSON (metrics_json.h) and a column of runs.csv. The pulse summaries
  // are not: the joint's JSON lists its pulses instead. Tool metrics are not either: they
  // have their own key in the tool's JSON and their own column (MetricsIn(kTool)).
  bool joint_key = true;
  bool gated = false;           // the regression thresholds bound it (MakeThresholds)
  bool campaign_score = false;  // a campaign's "score" may name it (summed over the joints)
};

// Every metric, in enum order.
std::span<const MetricInfo> Metrics();
const MetricInfo& MetricInfoOf(Metric metric);
std::string_view MetricKey(Metric metric);
// The value of a joint-scope metric for one joint, or of a tool-scope one for the run. Asking a
// metric of the other scope is a bug (EODBENCH_DEMAND).
std::optional<double> MetricValue(Metric metric, const JointMetrics& joint);
std::optional<double> MetricValue(Metric metric, const ToolMetrics& tool);

// The metrics of `scope`, in table order.
std::vector<Metric> MetricsIn(MetricScope scope);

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
