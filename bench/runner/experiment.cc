#include "bench/runner/experiment.h"

#include <numbers>

#include "bench/plant/plant_model.h"
#include "bench/runner/run_report.h"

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

PreparedScenario PrepareScenario(Scenario scenario) {
  const ModelPtr model = LoadModel(scenario.model);
  return PrepareScenario(std::move(scenario), *model);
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

PreparedScenario PrepareScenario(Scenario scenario, const mjModel& model) {
  PreparedScenario prepared;
  prepared.scenario = std::move(scenario);
  prepared.model = CopyModel(model);
  if (prepared.scenario.plant.HasBacklash()) {
    prepared.backlash_model = BuildBacklashModel(prepared.scenario.model,
                                                 prepared.scenario.plant.backlash_deg * kRadPerDeg);
  }
  FinishPreparing(prepared);
  return prepared;
}

PreparedScenario PrepareScenario(Scenario scenario, ModelCache& cache) {
  PreparedScenario prepared;
  prepared.scenario = std::move(scenario);
  prepared.model = CopyModel(cache.Rigid(prepared.scenario.model));
  if (prepared.scenario.plant.HasBacklash()) {
    prepared.backlash_model = cache.Backlash(prepared.scenario.model,
                                             prepared.scenario.plant.backlash_deg * kRadPerDeg);
  }
  FinishPreparing(prepared);
  return prepared;
}

PreparedScenario PrepareScenario(const std::filesystem::path& path) {
  return PrepareScenario(ReadScenario(path));
}

PreparedScenario PrepareScenario(const std::filesystem::path& path,
                                 const std::optional<std::filesystem::path>& model) {
  Scenario scenario = ReadScenario(path);
  if (model) scenario.model = *model;
  return PrepareScenario(std::move(scenario));
}

RunResult SimulateAndScore(const PreparedScenario& prepared, Controller& controller,
                           std::vector<JointMetrics>* metrics, TraceDetail detail) {
  RunResult result = Simulate(prepared.scenario, prepared.PlantModel(), controller, detail);
  *metrics = ComputeRunMetrics(result, prepared.voltage_limit, prepared.scenario.plant.disturbances);
  return result;
}

ExperimentRun RunExperiment(const PreparedScenario& prepared, const std::string& controller,
                            const std::optional<std::filesystem::path>& params_file,
                            const std::optional<std::filesystem::path>& voltages_file) {
  ExperimentRun run;
  run.controller = BuildController(controller, prepared.scenario, prepared.Context(), params_file,
                                   voltages_file);
  run.result = SimulateAndScore(prepared, *run.controller.controller, &run.metrics);
  run.report = RunReport(prepared.scenario, run.controller, run.result, run.metrics);
  return run;
}

}  // namespace eodbench
