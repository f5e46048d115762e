#ifndef EODBENCH_BENCH_CAMPAIGN_RUN_ROW_H_
#define EODBENCH_BENCH_CAMPAIGN_RUN_ROW_H_

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bench/campaign/campaign.h"
#include "bench/metrics/metric_table.h"
#include "bench/metrics/metrics.h"
#include "bench/metrics/tool_metrics.h"
#include "controllers/common/types.h"

namespace eodbench {

// One row of runs.csv: one sample x scenario x controller. Columns:
//   run, sample, scenario, controller, <each varied pointer>, status, failed,
//   <metric>_q1, <metric>_q2, <metric>_q3 for each of kRowMetrics, reason
// Numbers in shortest round-trip form, empty cells for "no value" (a settling time that never
// came, or any metric of a run that did not finish). status is "ok", "diverged" (the
// simulation failed; reason says why), "invalid" (this sample's scenario was refused; reason
// says why), "crashed" (the law threw, crashed or ended its process; reason names the law and
// the simulated time reached) or "timed_out" (the run overran its wall-clock deadline,
// bench/catalog/run_guard.h; reason likewise). failed is 1 if the run diverged, crashed or timed
// out, or failed the campaign's criterion (FailureCriterion, campaign.h: a joint never settled,
// or the tool's limit cycle above its mm threshold, or with "joint" a joint's above
// kLimitCycleFailure), else 0 (and 0 for invalid runs, which are not counted). After the joint
// columns come the tool metrics' (metric_table.h, MetricScope::kTool), one column each, named by
// the key: tool_rmse, tool_steady_rmse, tool_limit_cycle (mm).

// The metrics of each row, per joint, in column order: every joint key of the metric table
// (bench/metrics/metric_table.h), in its order.
std::span<const Metric> RunRowMetrics();
// The index k of `metric` in RunRowMetrics(), as in RunRow::metrics[k].
// @throws std::invalid_argument if it is not a column of runs.csv.
std::size_t RunRowColumn(Metric metric);

// The tool metrics of each row, in column order (every tool-scope metric, in table order).
std::span<const Metric> RunRowToolMetrics();
// The index k of `metric` in RunRowToolMetrics(), as in RunRow::tool[k].
// @throws std::invalid_argument if it is not a tool column of runs.csv.
std::size_t RunRowToolColumn(Metric metric);

enum class RowStatus { kOk, kDiverged, kInvalid, kCrashed, kTimedOut };
std::string_view RowStatusName(RowStatus status);

struct RunRow {
  long long run = 0;  // (sample * scenarios + scenario) * controllers + controller
  long long sample = 0;
  std::size_t scenario = 0;
  std::size_t controller = 0;
  std::vector<nlohmann::json> values;  // the drawn values, in campaign.vary's order
  RowStatus status = RowStatus::kOk;
  bool failed = false;
  // metric k of RunRowMetrics(), joint j: metrics[k][j]
  std::vector<std::array<std::optional<double>, kJoints>> metrics;
  // tool metric k of RunRowToolMetrics(): tool[k]
  std::vector<std::optional<double>> tool;
  std::string reason;  // empty when ok; commas and line breaks replaced
};

// A row's metrics from a finished run's (kOk) per-joint and tool metrics, and whether it failed
// under `criterion`.
void FillRunRowMetrics(const std::vector<JointMetrics>& joints, const ToolMetrics& tool,
                       const FailureCriterion& criterion, RunRow& row);

// The header line of runs.csv for `campaign` (no line break).
std::string RunRowHeader(const Campaign& campaign);

// The CSV line of `row` (no line break).
std::string FormatRunRow(const Campaign& campaign, const RunRow& row);

// Parses a line FormatRunRow() wrote; std::invalid_argument if it is not one for `campaign`.
RunRow ParseRunRow(const Campaign& campaign, std::string_view line);

// The value of metric `metric` of `row`, summed over the joints (for the pairwise score);
// empty if any joint has none or the row has no such column.
std::optional<double> SumOverJoints(const RunRow& row, Metric metric);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CAMPAIGN_RUN_ROW_H_
