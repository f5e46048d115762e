#include "bench/metrics/metrics_json.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace eodbench {
namespace {

// nlohmann would write NaN as null and so hide the fault; a metric is a number or absent.
nlohmann::json Finite(double value, const char* key) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("metric '") + key + "' is not a finite number");
  }
  return value;
}

nlohmann::json Optional(const std::optional<double>& value, const char* key) {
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
  };
}

void to_json(nlohmann::json& j, const JointTrackingMetrics& m) {
  j = nlohmann::json{
      {"joint", m.joint},
      {"rmse", Finite(m.rmse, "rmse")},
      {"iae", Finite(m.iae, "iae")},
      {"rmse_10s", Finite(m.rmse_10s, "rmse_10s")},
      {"iae_paper", Finite(m.iae_paper, "iae_paper")},
      {"settling_time", Optional(m.settling_time, "settling_time")},
      {"max_error_after_settling",
       Optional(m.max_error_after_settling, "max_error_after_settling")},
      {"steady_rmse", Optional(m.steady_rmse, "steady_rmse")},
      {"limit_cycle", Finite(m.limit_cycle, "limit_cycle")},
      {"measured_segments", m.measured_segments},
      {"unsettled_segments", m.unsettled_segments},
      {"segments", m.segments},
  };
}

void to_json(nlohmann::json& j, const JointControlMetrics& m) {
  j = nlohmann::json{
      {"effort", Finite(m.effort, "effort")},
      {"saturation_fraction", Finite(m.saturation_fraction, "saturation_fraction")},
      {"chattering", Finite(m.chattering, "chattering")},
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
  j = m.tracking;
  j["disturbances"] = m.disturbances;
  if (m.control) {
    j.update(nlohmann::json(*m.control));
  } else {
    j["effort"] = nullptr;
    j["saturation_fraction"] = nullptr;
    j["chattering"] = nullptr;
  }
}

void to_json(nlohmann::json& j, const TraceMetrics& m) {
  j = nlohmann::json{
      {"rows", m.rows},
      {"t_start", Finite(m.t_start, "t_start")},
      {"t_end", Finite(m.t_end, "t_end")},
      {"voltage_limit", Finite(m.voltage_limit, "voltage_limit")},
      {"control_samples",
       m.control_samples ? nlohmann::json(*m.control_samples) : nlohmann::json(nullptr)},
      {"control_sample_source", m.control_samples
                                    ? nlohmann::json(m.control_samples_from_column ? "sample"
                                                                                   : "rows")
                                    : nlohmann::json(nullptr)},
      {"joints", m.joints},
  };
}

}  // namespace eodbench
