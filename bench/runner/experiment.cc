#include "bench/runner/experiment.h"

#include "bench/runner/run_report.h"

namespace eodbench {

PreparedScenario PrepareScenario(const std::filesystem::path& path) {
  PreparedScenario prepared;
  prepared.scenario = ReadScenario(path);
  prepared.model = LoadModel(prepared.scenario.model);
  PlantParameters nominal = ReadPlantParameters(*prepared.model);
  nominal.payload.mass = 0.0;  // the payload is unknown to every controller
  prepared.nominal.emplace(nominal);
  return prepared;
}

ExperimentRun RunExperiment(const PreparedScenario& prepared, const std::string& controller,
                            const std::optional<std::filesystem::path>& params_file,
                            const std::optional<std::filesystem::path>& voltages_file) {
  ExperimentRun run;
  run.controller = BuildController(controller, prepared.scenario, *prepared.nominal, params_file,
                                   voltages_file);
  run.result = Simulate(prepared.scenario, *prepared.model, *run.controller.controller);
  const double limit = prepared.nominal->parameters().motors[0].voltage_limit;
  run.metrics = ComputeRunMetrics(prepared.scenario, run.result, limit);
  run.report = RunReport(prepared.scenario, run.controller, run.result, run.metrics);
  return run;
}

}  // namespace eodbench
