#include "bench/runner/run_report.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <numbers>

#include "bench/metrics/metrics_json.h"
#include "bench/runner/controller_setup.h"
#include "bench/version.h"

namespace eodbench {

std::vector<JointMetrics> ComputeRunMetrics(const RunResult& result, const Vec3& voltage_limit,
                                            std::span<const TorquePulse> pulses) {
  std::vector<JointMetrics> joints;
  if (result.status != RunStatus::kOk) return joints;
  const Trace& trace = result.trace;
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;
  std::vector<double> qd(trace.rows()), q(trace.rows());
  std::vector<double> sample_u(result.sample_u.size());
  std::vector<Pulse> by_start;
  for (const TorquePulse& p : pulses) by_start.push_back({p.joint + 1, p.t, p.duration});
  std::stable_sort(by_start.begin(), by_start.end(),
                   [](const Pulse& a, const Pulse& b) { return a.start < b.start; });
  for (int i = 0; i < kJoints; ++i) {
    ControlSettings control;
    control.voltage_limit = voltage_limit[i];
    for (size_t r = 0; r < trace.rows(); ++r) {
      qd[r] = trace.qd[r][i] * kDegPerRad;
      q[r] = trace.q[r][i] * kDegPerRad;
    }
    for (size_t k = 0; k < sample_u.size(); ++k) sample_u[k] = result.sample_u[k][i];
    JointMetrics m;
    m.tracking = ComputeTrackingMetrics(i + 1, trace.t, qd, q);
    m.control = ComputeControlMetrics(result.sample_t, sample_u, trace.t.back(), control);
    if (!by_start.empty())
      m.disturbances = ComputeDisturbanceMetrics(i + 1, trace.t, qd, q, by_start);
    joints.push_back(std::move(m));
  }
  return joints;
}

std::optional<ToolMetrics> ComputeRunToolMetrics(const RunResult& result,
                                                 const std::vector<JointMetrics>& joints) {
  if (result.status != RunStatus::kOk || joints.size() != kJoints) return std::nullopt;
  const Trace& trace = result.trace;
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;
  std::array<std::vector<double>, kJoints> qd, q;
  for (int i = 0; i < kJoints; ++i) {
    qd[i].resize(trace.rows());
    q[i].resize(trace.rows());
    for (size_t r = 0; r < trace.rows(); ++r) {
      qd[i][r] = trace.qd[r][i] * kDegPerRad;
      q[i][r] = trace.q[r][i] * kDegPerRad;
    }
  }
  return ComputeToolMetrics({trace.t, {qd[0], qd[1], qd[2]}, {q[0], q[1], q[2]}}, joints);
}

nlohmann::json RunReport(const Scenario& scenario, const RunPlan& controller,
                         const RunResult& result, const std::vector<JointMetrics>& metrics,
                         const nlohmann::json& provenance) {
  nlohmann::json j;
  j["scenario"] = scenario.name;
  j["controller"] = controller.name;
  j["status"] = RunStatusName(result.status);
  if (result.status != RunStatus::kOk) {
    j["failure"] = {{"time", result.failure_time}, {"reason", result.failure_reason}};
  } else {
    j["failure"] = nullptr;
  }
  if (metrics.empty()) {
    j["metrics"] = nullptr;
  } else {
    const std::optional<ToolMetrics> tool = ComputeRunToolMetrics(result, metrics);
    j["metrics"] = {{"joints", metrics},
                    {"tool", tool ? nlohmann::json(*tool) : nlohmann::json(nullptr)}};
  }
  j["parameters"] = ParametersToJson(controller.parameters);
  j["scenario_definition"] = scenario.source;
  j["versions"] = {{"eodbench", kVersion}, {"mujoco", mj_versionString()}};
  j["provenance"] = provenance;
  j["timing"] = {{"wall_time_s", result.wall_seconds},
                 {"update_ns_mean", result.update_ns_mean},
                 {"update_ns_max", result.update_ns_max}};
  return j;
}

}  // namespace eodbench
