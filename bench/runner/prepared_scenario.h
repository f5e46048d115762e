#ifndef EODBENCH_BENCH_RUNNER_PREPARED_SCENARIO_H_
#define EODBENCH_BENCH_RUNNER_PREPARED_SCENARIO_H_

#include <filesystem>
#include <optional>

#include "bench/plant/mujoco_model.h"
#include "bench/runner/model_cache.h"
#include "bench/scenario/scenario.h"
#include "controllers/common/controller.h"
#include "controllers/common/nominal_model.h"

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
  std::optional<NominalModel> nominal;               // what the controllers are told
  Vec3 voltage_limit = Vec3::Zero();                 // V, per joint, of the nominal motors

  // What a controller built for this scenario is given.
  ControllerContext Context() const;
  // The model the plant simulates (Simulate's `model`): the backlash model if there is one.
  const mjModel& PlantModel() const { return backlash_model ? *backlash_model : *model; }
};

// Compiles the scenario's models and the controllers' nominal model. With `cache`, the MJCF
// and the backlash model come from it (compiled once per cache, not once per call: campaigns,
// identify and sensitivity keep one per worker); the result is bit for bit the same.
PreparedScenario PrepareScenario(Scenario scenario, ModelCache* cache = nullptr);
// The scenario file at `path` (ReadScenario), on the MJCF `model` instead of its own if given
// (--model).
PreparedScenario PrepareScenario(const std::filesystem::path& path,
                                 const std::optional<std::filesystem::path>& model = {});

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RUNNER_PREPARED_SCENARIO_H_
