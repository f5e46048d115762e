#ifndef EODBENCH_BENCH_RUNNER_EXPERIMENT_H_
#define EODBENCH_BENCH_RUNNER_EXPERIMENT_H_

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "bench/metrics/metrics.h"
#include "bench/plant/mujoco_model.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/model_cache.h"
#include "bench/runner/simulation.h"

namespace eodbench {

// The one rule for what the controllers are told about the plant, which every caller (run,
// tables, tune, render, the tests) goes through: the links and motors of the scenario's MJCF
// at their nominal values, and nothing else. `model` is the MJCF as compiled (LoadModel),
// never the plant's own model: no payload (it is unknown to every controller), no friction
// (the worm gear's drag is unknown too: NominalModel has no friction term), none of the
// scenario's real-arm effects (`plant`, `disturbances`, `payload_attach_at`,
// `sensors.latency_samples`: the controllers assume the ideal arm at 12 V), and each joint's
// voltage limit from its own motor.
PlantParameters ControllerView(const mjModel& model);

// A scenario ready to run: validated, its model compiled, and the nominal model the
// controllers get (ControllerView of the same MJCF).
struct PreparedScenario {
  Scenario scenario;
  ModelPtr model{nullptr, mj_deleteModel};  // the MJCF as compiled: nominal model, rendering
  ModelPtr backlash_model{nullptr, mj_deleteModel};  // BuildBacklashModel's, with backlash
  std::optional<NominalModel> nominal;      // what the controllers are told
  Vec3 voltage_limit = Vec3::Zero();        // V, per joint, of the nominal motors

  // What a controller built for this scenario is given.
  ControllerContext Context() const;
  // The model the plant simulates (Simulate's `model`): the backlash model if there is one.
  const mjModel& PlantModel() const { return backlash_model ? *backlash_model : *model; }
};

PreparedScenario PrepareScenario(Scenario scenario);
PreparedScenario PrepareScenario(const std::filesystem::path& path);
// The scenario at `path` on the MJCF `model` instead of its own, if given (--model).
PreparedScenario PrepareScenario(const std::filesystem::path& path,
                                 const std::optional<std::filesystem::path>& model);
// The same with the scenario's MJCF already compiled as `model` (copied).
PreparedScenario PrepareScenario(Scenario scenario, const mjModel& model);
// The same with the models from `cache` (the MJCF and, with backlash, its backlash model):
// for campaigns, which compile each model once per thread rather than once per run. The
// result equals PrepareScenario(scenario)'s bit for bit.
PreparedScenario PrepareScenario(Scenario scenario, ModelCache& cache);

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

// Simulates an already built controller on the scenario and scores it (no report). With
// TraceDetail::kMetrics the result's trace holds only what the metrics need.
RunResult SimulateAndScore(const PreparedScenario& prepared, Controller& controller,
                           std::vector<JointMetrics>* metrics,
                           TraceDetail detail = TraceDetail::kFull);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RUNNER_EXPERIMENT_H_
