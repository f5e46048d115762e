#include "bench/runner/prepared_scenario.h"

#include <numbers>

#include "bench/plant/plant_model.h"

namespace eodbench {

PlantParameters ControllerView(const mjModel& model) {
  PlantParameters nominal = ReadPlantParameters(model);
  nominal.payload.mass = 0.0;  // the payload is unknown to every controller
  return nominal;
}

ControllerContext PreparedScenario::Context() const {
  ControllerContext context;
  context.model = &*nominal;
  context.control_period = scenario.control_period;
  return context;
}

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// The rest of PrepareScenario once `prepared` has its scenario and models.
void FinishPreparing(PreparedScenario& prepared) {
  prepared.nominal.emplace(ControllerView(*prepared.model));
  for (int i = 0; i < kJoints; ++i) {
    prepared.voltage_limit[i] = prepared.nominal->parameters().motors[i].voltage_limit;
  }
}

}  // namespace

PreparedScenario PrepareScenario(Scenario scenario, ModelCache* cache) {
  PreparedScenario prepared;
  prepared.scenario = std::move(scenario);
  const Scenario& s = prepared.scenario;
  prepared.model = cache != nullptr ? CopyModel(cache->Rigid(s.model)) : LoadModel(s.model);
  if (s.plant.HasBacklash()) {
    const Vec3 play = s.plant.backlash_deg * kRadPerDeg;
    prepared.backlash_model =
        cache != nullptr ? cache->Backlash(s.model, play) : BuildBacklashModel(s.model, play);
  }
  FinishPreparing(prepared);
  return prepared;
}

PreparedScenario PrepareScenario(const std::filesystem::path& path,
                                 const std::optional<std::filesystem::path>& model) {
  Scenario scenario = ReadScenario(path);
  if (model) scenario.model = *model;
  return PrepareScenario(std::move(scenario));
}

}  // namespace eodbench
