#ifndef EODBENCH_BENCH_RUNNER_EXPERIMENT_H_
#define EODBENCH_BENCH_RUNNER_EXPERIMENT_H_

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/metrics/metrics.h"
#include "bench/runner/prepared_scenario.h"
#include "bench/runner/run_plan.h"
#include "bench/runner/simulation.h"

namespace eodbench {

struct ExperimentRun {
  RunPlan controller;
  RunResult result;
  std::vector<JointMetrics> metrics;
  nlohmann::json report;  // RunReport()
};

// Builds the controller (MakeRunPlan: InputError on bad names or parameters, or a run past the
// memory budget), simulates and scores it. Thread-safe: `prepared` is only read.
ExperimentRun RunExperiment(const PreparedScenario& prepared, const ControllerRequest& request);
// The same for the law called `controller` with its defaults and the scenario's gains.
ExperimentRun RunExperiment(const PreparedScenario& prepared, const std::string& controller);

// Simulates an already built controller on the scenario and scores it (no report). With
// TraceDetail::kMetrics the result's trace holds only what the metrics need.
RunResult SimulateAndScore(const PreparedScenario& prepared, Controller& controller,
                           std::vector<JointMetrics>* metrics,
                           TraceDetail detail = TraceDetail::kFull);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RUNNER_EXPERIMENT_H_
