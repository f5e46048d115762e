#include "bench/metrics/metric_table.h"

#include <algorithm>
#include <stdexcept>

#include "bench/io/demand.h"

namespace eodbench {
namespace {

// A member of JointTrackingMetrics (a double or an optional).
template <auto field>
std::optional<double> Tracking(const JointMetrics& joint) {
  return joint.tracking.*field;
}

// A member of JointControlMetrics; none without recorded voltages.
template <double JointControlMetrics::*field>
std::optional<double> Control(const JointMetrics& joint) {
  if (!joint.control) return std::nullopt;
  return *joint.control.*field;
}

std::optional<double> PeakDeviation(const JointMetrics& joint) {
  double peak = 0.0;
  for (const DisturbanceMetrics& d : joint.disturbances) peak = std::max(peak, d.peak_deviation);
  return peak;
}

std::optional<double> SlowestRecovery(const JointMetrics& joint) {
  double slowest = 0.0;
  for (const DisturbanceMetrics& d : joint.disturbances) {
    if (!d.recovery_time) return std::nullopt;
    slowest = std::max(slowest, *d.recovery_time);
  }
  return slowest;
}

// A member of ToolMetrics (a double or an optional).
template <auto field>
std::optional<double> Tool(const ToolMetrics& tool) {
  return tool.*field;
}

using T = JointTrackingMetrics;
using C = JointControlMetrics;

// Defaults of MetricInfo: lower is better, a joint key, neither gated nor a campaign score.
constexpr MetricInfo kMetrics[] = {
    {.metric = Metric::kRmse,
     .key = "rmse",
     .name = "RMSE",
     .unit = "deg",
     .description = "root-mean-square tracking error over the whole run (eq. 49)",
     .value = Tracking<&T::rmse>,
     .gated = true,
     .campaign_score = true},
    {.metric = Metric::kIae,
     .key = "iae",
     .name = "IAE",
     .unit = "deg·s",
     .description = "integral of the absolute tracking error over the whole run (eq. 49)",
     .value = Tracking<&T::iae>,
     .gated = true,
     .campaign_score = true},
    {.metric = Metric::kRmse10s,
     .key = "rmse_10s",
     .name = "RMSE₁₀",
     .unit = "deg",
     .description = "RMSE over the first 10 s, the paper's apparent window",
     .value = Tracking<&T::rmse_10s>,
     .campaign_score = true},
    {.metric = Metric::kIaePaper,
     .key = "iae_paper",
     .name = "IAE (paper)",
     .unit = "deg·s^½",
     .description = "sqrt of the integral of e^2 over the first 10 s: the paper's apparent IAE",
     .value = Tracking<&T::iae_paper>,
     .campaign_score = true},
    {.metric = Metric::kSettlingTime,
     .key = "settling_time",
     .name = "settling",
     .unit = "s",
     .description = "time to enter the 2.5 % band for good, mean over the measured segments",
     .value = Tracking<&T::settling_time>,
     .gated = true},
    {.metric = Metric::kSteadyRmse,
     .key = "steady_rmse",
     .name = "steady RMSE",
     .unit = "deg",
     .description = "RMSE over the segments' steady windows, after each transient",
     .value = Tracking<&T::steady_rmse>,
     .gated = true,
     .campaign_score = true},
    {.metric = Metric::kLimitCycle,
     .key = "limit_cycle",
     .name = "limit cycle",
     .unit = "deg",
     .description = "peak to peak of the signed error over a segment's last 2 s, the largest",
     .value = Tracking<&T::limit_cycle>,
     .gated = true,
     .campaign_score = true},
    {.metric = Metric::kMaxErrorAfterSettling,
     .key = "max_error_after_settling",
     .name = "max error after settling",
     .unit = "deg",
     .description = "largest |e| after the error first entered its band, over the segments",
     .value = Tracking<&T::max_error_after_settling>},
    {.metric = Metric::kEffort,
     .key = "effort",
     .name = "effort",
     .unit = "V²·s",
     .description = "integral of u^2 over the run, the voltage held between samples",
     .value = Control<&C::effort>,
     .campaign_score = true},
    {.metric = Metric::kSaturationFraction,
     .key = "saturation_fraction",
     .name = "saturation",
     .unit = "1",
     .description = "share of the control samples at the voltage limit",
     .value = Control<&C::saturation_fraction>},
    {.metric = Metric::kChattering,
     .key = "chattering",
     .name = "chattering",
     .unit = "V/s",
     .description = "total variation of the command per second of run",
     .value = Control<&C::chattering>},
    {.metric = Metric::kPeakDeviation,
     .key = "peak_deviation",
     .name = "peak deviation",
     .unit = "deg",
     .description = "largest |e| after a torque pulse, the worst of the joint's pulses",
     .value = PeakDeviation,
     .joint_key = false},
    {.metric = Metric::kRecoveryTime,
     .key = "recovery_time",
     .name = "recovery",
     .unit = "s",
     .description = "from a pulse's end until |e| <= 0.25 deg holds, the slowest pulse's",
     .value = SlowestRecovery,
     .joint_key = false},
    {.metric = Metric::kOvershoot,
     .key = "overshoot",
     .name = "overshoot",
     .unit = "%",
     .description = "how far past the reference a step went, in % of the step, the worst segment's",
     .value = Tracking<&T::overshoot>},
    {.metric = Metric::kRiseTime,
     .key = "rise_time",
     .name = "rise",
     .unit = "s",
     .description = "from 10 % to 90 % of a step, mean over the measured segments",
     .value = Tracking<&T::rise_time>},
    {.metric = Metric::kPeakTime,
     .key = "peak_time",
     .name = "peak time",
     .unit = "s",
     .description = "from a step's start to its largest progress, mean over the measured segments",
     .value = Tracking<&T::peak_time>},
    {.metric = Metric::kToolRmse,
     .key = "tool_rmse",
     .name = "tool RMSE",
     .unit = "mm",
     .description = "RMS distance of the gripper from where the reference puts it, whole run",
     .scope = MetricScope::kTool,
     .tool_value = Tool<&ToolMetrics::rmse>,
     .joint_key = false},
    {.metric = Metric::kToolSteadyRmse,
     .key = "tool_steady_rmse",
     .name = "tool steady RMSE",
     .unit = "mm",
     .description = "the same over the intervals where every joint is past its transient",
     .scope = MetricScope::kTool,
     .tool_value = Tool<&ToolMetrics::steady_rmse>,
     .joint_key = false},
    {.metric = Metric::kToolLimitCycle,
     .key = "tool_limit_cycle",
     .name = "tool limit cycle",
     .unit = "mm",
     .description = "largest diameter of the gripper's error over a segment's last 2 s",
     .scope = MetricScope::kTool,
     .tool_value = Tool<&ToolMetrics::limit_cycle>,
     .joint_key = false},
};

constexpr bool InEnumOrder() {
  for (size_t k = 0; k < std::size(kMetrics); ++k) {
    if (static_cast<size_t>(kMetrics[k].metric) != k) return false;
  }
  return std::size(kMetrics) == static_cast<size_t>(Metric::kToolLimitCycle) + 1;
}
static_assert(InEnumOrder(), "one row per Metric, in enum order");

// That each row has the accessor of its scope, and only that one, is checked by
// MetricTable.EachRowHasTheAccessorOfItsScope (tests/bench/metric_table_test.cc), not by a
// static_assert: GCC's sanitizer build does not take function-pointer comparisons as constant.

}  // namespace

std::span<const MetricInfo> Metrics() { return kMetrics; }

const MetricInfo& MetricInfoOf(Metric metric) { return kMetrics[static_cast<size_t>(metric)]; }

std::string_view MetricKey(Metric metric) { return MetricInfoOf(metric).key; }

std::optional<double> MetricValue(Metric metric, const JointMetrics& joint) {
  const MetricInfo& info = MetricInfoOf(metric);
  EODBENCH_DEMAND(info.scope == MetricScope::kJoint, info.key);
  return info.value(joint);
}

std::optional<double> MetricValue(Metric metric, const ToolMetrics& tool) {
  const MetricInfo& info = MetricInfoOf(metric);
  EODBENCH_DEMAND(info.scope == MetricScope::kTool, info.key);
  return info.tool_value(tool);
}

std::vector<Metric> MetricsIn(MetricScope scope) {
  std::vector<Metric> metrics;
  for (const MetricInfo& info : kMetrics) {
    if (info.scope == scope) metrics.push_back(info.metric);
  }
  return metrics;
}

std::vector<Metric> MetricsWith(bool MetricInfo::*flag) {
  std::vector<Metric> metrics;
  for (const MetricInfo& info : kMetrics) {
    if (info.*flag) metrics.push_back(info.metric);
  }
  return metrics;
}

std::optional<Metric> FindMetric(std::string_view key) {
  for (const MetricInfo& info : kMetrics) {
    if (info.key == key) return info.metric;
  }
  return std::nullopt;
}

Metric MetricFromKey(std::string_view key, bool MetricInfo::*flag) {
  const std::optional<Metric> metric = FindMetric(key);
  if (metric && (flag == nullptr || MetricInfoOf(*metric).*flag)) return *metric;
  std::string list;
  for (const MetricInfo& info : kMetrics) {
    if (flag == nullptr || info.*flag) list += (list.empty() ? "" : ", ") + std::string(info.key);
  }
  throw std::invalid_argument("expected one of " + list + ", got \"" + std::string(key) + "\"");
}

bool MetricBetter(Metric metric, const std::optional<double>& a, const std::optional<double>& b) {
  if (!a) return false;
  if (!b) return true;
  return MetricInfoOf(metric).lower_is_better ? *a < *b : *a > *b;
}

}  // namespace eodbench
