// eodbench run: one scenario, one controller.
#include <filesystem>
#include <iostream>
#include <optional>

#include "bench/cli/commands.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/output_set.h"
#include "bench/runner/experiment.h"
#include "bench/runner/memory_budget.h"
#include "bench/runner/provenance.h"
#include "bench/runner/run_report.h"

namespace eodbench {
namespace {

struct RunOptions {
  std::filesystem::path scenario;
  std::string controller;
  std::optional<std::filesystem::path> params;
  std::optional<std::filesystem::path> voltages;
  std::optional<std::filesystem::path> trace;
  std::optional<std::filesystem::path> out;
  std::optional<std::filesystem::path> model;
};

void Run(const RunOptions& options) {
  // Everything is read and checked before anything runs or is written: the inputs, the
  // output paths, the memory the run will need.
  const PreparedScenario prepared = PrepareScenario(options.scenario, options.model);
  const Scenario& scenario = prepared.scenario;
  const RunPlan built = MakeRunPlan(prepared, {.law = options.controller,
                                               .params_file = options.params,
                                               .voltages_file = options.voltages,
                                               .csv_trace = options.trace.has_value()});
  const std::string stem = scenario.name + "-" + built.name;

  OutputSet outputs;
  for (const auto& input : {std::optional(options.scenario), std::optional(scenario.model),
                            options.params, options.voltages}) {
    if (input) outputs.AddInput(*input);
  }
  std::optional<size_t> trace, report;
  if (options.trace) trace = outputs.AddFile(*options.trace, "--trace");
  if (options.out) {
    outputs.AddFolder(*options.out, "--out");
    report = outputs.AddFile(*options.out / (stem + ".json"), "--out");
  }

  std::vector<JointMetrics> metrics;
  const RunResult result = Translate<MujocoError>(
      MujocoStopped(scenario.file, scenario.model),
      [&] { return SimulateAndScore(prepared, *built.controller, &metrics); });
  if (trace) outputs.Put(*trace, TraceCsv(result.trace, built.name));
  if (report) {
    std::vector<FileDigest> inputs = ScenarioDigests(options.scenario, scenario.model);
    if (options.params) inputs.push_back(InputDigest("params", *options.params));
    if (options.voltages) inputs.push_back(InputDigest("voltages", *options.voltages));
    outputs.Put(*report,
                RunReport(scenario, built, result, metrics, ProvenanceJson(inputs)).dump(2) + "\n");
  }
  outputs.Commit();

  // When the trace went to stdout, stdout holds only the trace.
  std::ostream& summary = outputs.WritesToStdout() ? std::cerr : std::cout;
  summary << stem << ": " << RunStatusName(result.status);
  if (result.status != RunStatus::kOk) {
    summary << " at t = " << FormatExact(result.failure_time) << " s (" << result.failure_reason
            << ")";
  }
  for (const JointMetrics& m : metrics) {
    summary << "  q" << m.tracking.joint << " rmse " << FormatSignificant(m.tracking.rmse, 6)
            << " iae " << FormatSignificant(m.tracking.iae, 6);
  }
  summary << "  (" << FormatSignificant(result.wall_seconds, 3) << " s)\n";
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Simulate one scenario with one controller");
  run->add_option("--scenario", options->scenario, "Scenario JSON (scenarios/exp1.json, ...)")
      ->required();
  run->add_option("--controller", options->controller, "Controller: one of " + CatalogNames())
      ->required();
  run->add_option("--params", options->params,
                  "JSON file of parameter overrides for the controller: {\"name\": value, ...}");
  run->add_option("--voltages", options->voltages,
                  "CSV t,u1,u2,u3 (s, V) for --controller replay; held between rows");
  run->add_option("--trace", options->trace,
                  "Write the per-step trace CSV here (a FIFO, /dev/stdout or a device is "
                  "written directly)");
  run->add_option("--model", options->model,
                  "MJCF to simulate instead of the scenario's \"model\"");
  run->add_option("--out", options->out, "Write DIR/<scenario>-<controller>.json here");
  run->callback([options] { Run(*options); });
}

}  // namespace eodbench
