#ifndef EODBENCH_BENCH_METRICS_METRICS_JSON_H_
#define EODBENCH_BENCH_METRICS_METRICS_JSON_H_

// The JSON form of the metrics, used by `eodbench metrics` and in reports. Keys are the
// struct members' names; units are those of metrics.h (deg, s, V). An empty optional is
// null (shown as "—" in tables). NaN and infinity are never written: a non-finite value
// throws std::invalid_argument naming the key (the metric functions never produce one).
//
//   segment: {"start", "end", "e0", "skipped", "settling_time", "max_error_after_band",
//             "steady_rmse", "limit_cycle", "overshoot", "rise_time", "peak_time"}
//   pulse:   {"joint", "start", "end", "window_end", "peak_deviation", "recovery_time"}
//   joint:   {"joint", "measured_segments", "unsettled_segments", "segments": [segment...],
//             "disturbances": [pulse...], and the key of every metric of metric_table.h that
//             is a joint key: "rmse", "iae", "rmse_10s", "iae_paper", "settling_time",
//             "steady_rmse", "limit_cycle", "max_error_after_settling", "effort",
//             "saturation_fraction", "chattering" (these three null when no voltages
//             were recorded), "overshoot", "rise_time", "peak_time"}
//   tool:    {the key of every tool metric of metric_table.h: "tool_rmse",
//             "tool_steady_rmse", "tool_limit_cycle" (mm)}
//   trace:   {"rows", "t_start", "t_end", "voltage_limit", "control_samples",
//             "control_sample_source": "sample" | "rows" | null, "joints": [joint...],
//             "tool": tool}

#include <nlohmann/json_fwd.hpp>
#include <span>

#include "bench/metrics/metric_table.h"
#include "bench/metrics/metrics.h"
#include "bench/metrics/tool_metrics.h"
#include "bench/metrics/trace_metrics.h"

namespace eodbench {

void to_json(nlohmann::json& j, const SegmentMetrics& m);
void to_json(nlohmann::json& j, const DisturbanceMetrics& m);
// The tracking and control keys of one joint in one flat object.
void to_json(nlohmann::json& j, const JointMetrics& m);
void to_json(nlohmann::json& j, const ToolMetrics& m);
void to_json(nlohmann::json& j, const TraceMetrics& m);

// {"<key>": {"unit", "description"}} of each of `metrics`, from the metric table: the top-level
// "metrics" of tables.json and summary.json, which names the unit of every metric key in the
// file (a campaign's `<key>_q1..3` columns have the unit of `<key>`). The unit is the table's
// text, e.g. "deg", "deg·s", "V²·s", "%", "1" (UTF-8).
nlohmann::json MetricUnitsJson(std::span<const Metric> metrics);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_METRICS_METRICS_JSON_H_
