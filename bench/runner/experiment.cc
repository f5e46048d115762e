#include "bench/runner/experiment.h"

#include "bench/runner/provenance.h"
#include "bench/runner/run_report.h"

namespace eodbench {

RunResult SimulateAndScore(const PreparedScenario& prepared, Controller& controller,
                           std::vector<JointMetrics>* metrics, TraceDetail detail) {
  RunResult result = Simulate(prepared.scenario, prepared.PlantModel(), controller, detail);
  *metrics =
      ComputeRunMetrics(result, prepared.voltage_limit, prepared.scenario.plant.disturbances);
  return result;
}

ExperimentRun RunExperiment(const PreparedScenario& prepared, const std::string& controller) {
  return RunExperiment(prepared, ControllerRequest{.law = controller});
}

ExperimentRun RunExperiment(const PreparedScenario& prepared, const ControllerRequest& request) {
  ExperimentRun run;
  run.controller = MakeRunPlan(prepared, request);
  run.result = SimulateAndScore(prepared, *run.controller.controller, &run.metrics);
  run.report =
      RunReport(prepared.scenario, run.controller, run.result, run.metrics,
                ProvenanceJson(ScenarioDigests(prepared.scenario.file, prepared.scenario.model)));
  return run;
}

}  // namespace eodbench
