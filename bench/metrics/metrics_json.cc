#include "bench/metrics/metrics_json.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

#include "bench/metrics/metric_table.h"

namespace eodbench {
namespace {

// nlohmann would write NaN as null and so hide the fault; a metric is a number or absent.
nlohmann::json Finite(double value, std::string_view key) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument("metric '" + std::string(key) + "' is not a finite number");
  }
  return value;
}

nlohmann::json Optional(const std::optional<double>& value, std::string_view key) {
  return value ? Finite(*value, key) : nlohmann::json(nullptr);
}

}  // namespace

void to_json(nlohmann::json& j, const SegmentMetrics& m) {
  j = nlohmann::json{
      {"start", Finite(m.start, "start")},
      {"end", Finite(m.end, "end")},
      {"e0", Finite(m.e0, "e0")},
      {"skipped", m.skipped},
      {"settling_time", Optional(m.settling_time, "settling_time")},
      {"max_error_after_band", Optional(m.max_error_after_band, "max_error_after_band")},
      {"steady_rmse", Optional(m.steady_rmse, "steady_rmse")},
      {"limit_cycle", Finite(m.limit_cycle, "limit_cycle")},
      {"overshoot", Optional(m.overshoot, "overshoot")},
      {"rise_time", Optional(m.rise_time, "rise_time")},
      {"peak_time", Optional(m.peak_time, "peak_time")},
  };
}

void to_json(nlohmann::json& j, const DisturbanceMetrics& m) {
  j = nlohmann::json{
      {"joint", m.joint},
      {"start", Finite(m.start, "start")},
      {"end", Finite(m.end, "end")},
      {"window_end", Finite(m.window_end, "window_end")},
      {"peak_deviation", Finite(m.peak_deviation, "peak_deviation")},
      {"recovery_time", Optional(m.recovery_time, "recovery_time")},
  };
}

void to_json(nlohmann::json& j, const JointMetrics& m) {
  // Built aside and moved into `j` once complete: a value refused half-way (a non-finite
  // metric throws) leaves `j` as it was, and nothing leaks when `j` is being constructed
  // (json's converting constructor does not destroy what a throwing to_json put into it).
  nlohmann::json out{
      {"joint", m.tracking.joint},
      {"measured_segments", m.tracking.measured_segments},
      {"unsettled_segments", m.tracking.unsettled_segments},
      {"segments", m.tracking.segments},
      {"disturbances", m.disturbances},
  };
  for (const MetricInfo& info : Metrics()) {
    if (info.joint_key) out[std::string(info.key)] = Optional(info.value(m), info.key);
  }
  j = std::move(out);
}

void to_json(nlohmann::json& j, const ToolMetrics& m) {
  nlohmann::json out = nlohmann::json::object();
  for (const Metric metric : MetricsIn(MetricScope::kTool)) {
    const std::string_view key = MetricKey(metric);
    out[std::string(key)] = Optional(MetricValue(metric, m), key);
  }
  j = std::move(out);
}

nlohmann::json MetricUnitsJson(std::span<const Metric> metrics) {
  nlohmann::json out = nlohmann::json::object();
  for (const Metric metric : metrics) {
    const MetricInfo& info = MetricInfoOf(metric);
    out[std::string(info.key)] = {{"unit", std::string(info.unit)},
                                  {"description", std::string(info.description)}};
  }
  return out;
}

void to_json(nlohmann::json& j, const TraceMetrics& m) {
  j = nlohmann::json{
      {"rows", m.rows},
      {"t_start", Finite(m.t_start, "t_start")},
      {"t_end", Finite(m.t_end, "t_end")},
      {"voltage_limit", Finite(m.voltage_limit, "voltage_limit")},
      {"control_samples",
       m.control_samples ? nlohmann::json(*m.control_samples) : nlohmann::json(nullptr)},
      {"control_sample_source",
       m.control_samples ? nlohmann::json(m.control_samples_from_column ? "sample" : "rows")
                         : nlohmann::json(nullptr)},
      {"joints", m.joints},
      {"tool", m.tool ? nlohmann::json(*m.tool) : nlohmann::json(nullptr)},
  };
}

}  // namespace eodbench
