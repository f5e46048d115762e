#ifndef EODBENCH_BENCH_RUNNER_RUN_REPORT_H_
#define EODBENCH_BENCH_RUNNER_RUN_REPORT_H_

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <vector>

#include "bench/metrics/metrics.h"
#include "bench/metrics/tool_metrics.h"
#include "bench/plant/plant_effects.h"
#include "bench/runner/run_plan.h"
#include "bench/runner/simulation.h"

namespace eodbench {

// The metrics of a finished run (bench/metrics/metrics.h), per joint: tracking on the true
// angles at every physics step (degrees), control on the voltage applied from each of the
// runner's control samples (saturated when |u| reaches that joint's `voltage_limit`, V).
// Empty if the run diverged.
// With `pulses` (a scenario's disturbances), each joint also gets the response to the pulses
// that hit it.
std::vector<JointMetrics> ComputeRunMetrics(const RunResult& result, const Vec3& voltage_limit,
                                            std::span<const TorquePulse> pulses = {});

// The metrics at the gripper (bench/metrics/tool_metrics.h) of a finished run whose per-joint
// metrics are `joints` (ComputeRunMetrics of the same result); none if the run diverged.
std::optional<ToolMetrics> ComputeRunToolMetrics(const RunResult& result,
                                                 const std::vector<JointMetrics>& joints);

// The run's JSON record (DIR/<scenario>-<controller>.json): status, metrics, the scenario and
// the parameters used, versions, what made it (`provenance`, bench/runner/provenance.h: the
// build, the plugins, and the digests of the scenario file, its model and every other input)
// and timing. "timing" holds what is not bit-for-bit repeatable (wall clock).
nlohmann::json RunReport(const Scenario& scenario, const RunPlan& controller,
                         const RunResult& result, const std::vector<JointMetrics>& metrics,
                         const nlohmann::json& provenance);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RUNNER_RUN_REPORT_H_
