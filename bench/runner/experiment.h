#ifndef EODBENCH_BENCH_RUNNER_EXPERIMENT_H_
#define EODBENCH_BENCH_RUNNER_EXPERIMENT_H_

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/metrics/metrics.h"
#include "bench/plant/mujoco_model.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/simulation.h"

namespace eodbench {

// A scenario ready to run: validated, its model compiled, the nominal model the
// controllers get (links + motors from the same MJCF, no payload, no friction knowledge).
struct PreparedScenario {
  Scenario scenario;
  ModelPtr model{nullptr, mj_deleteModel};
  std::optional<NominalModel> nominal;
};

PreparedScenario PrepareScenario(const std::filesystem::path& path);

struct ExperimentRun {
  BuiltController controller;
  RunResult result;
  std::vector<JointMetrics> metrics;
  nlohmann::json report;  // RunReport()
};

// Builds `controller` for the scenario (InputError on bad names/parameters), simulates and
// scores it. Thread-safe: `prepared` is only read.
ExperimentRun RunExperiment(const PreparedScenario& prepared, const std::string& controller,
                            const std::optional<std::filesystem::path>& params_file = {},
                            const std::optional<std::filesystem::path>& voltages_file = {});

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RUNNER_EXPERIMENT_H_
