// eodbench run: one scenario, one controller.
#include <filesystem>
#include <iostream>
#include <optional>

#include "bench/cli/commands.h"
#include "bench/io/files.h"
#include "bench/plant/mujoco_model.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/simulation.h"
#include "bench/scenario/scenario.h"

namespace eodbench {
namespace {

struct RunOptions {
  std::filesystem::path scenario;
  std::string controller;
  std::optional<std::filesystem::path> params;
  std::optional<std::filesystem::path> voltages;
  std::optional<std::filesystem::path> trace;
  std::optional<std::filesystem::path> out;
};

void Run(const RunOptions& options) {
  // Everything is read and checked before anything runs or is written.
  const Scenario scenario = ReadScenario(options.scenario);
  const ModelPtr model = LoadModel(scenario.model);
  PlantParameters nominal = ReadPlantParameters(*model);
  nominal.payload.mass = 0.0;  // the payload is unknown to every controller
  const NominalModel nominal_model(nominal);
  BuiltController built =
      BuildController(options.controller, scenario, nominal_model, options.params, options.voltages);

  const RunResult result = Simulate(scenario, *model, *built.controller);
  if (options.trace) WriteFileAtomically(*options.trace, TraceCsv(result.trace));
  std::cout << scenario.name << " / " << built.name << ": " << result.status;
  if (result.status != "ok") {
    std::cout << " at t = " << result.failure_time << " s (" << result.failure_reason << ")";
  }
  std::cout << ", " << result.trace.rows() << " rows, " << result.wall_seconds << " s\n";
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Simulate one scenario with one controller");
  run->add_option("--scenario", options->scenario, "Scenario JSON (scenarios/exp1.json, ...)")
      ->required();
  run->add_option("--controller", options->controller,
                  "Controller: a registered control law or 'replay'")
      ->required();
  run->add_option("--params", options->params,
                  "JSON file of parameter overrides for the controller: {\"name\": value, ...}");
  run->add_option("--voltages", options->voltages,
                  "CSV t,u1,u2,u3 (s, V) for --controller replay; held between rows");
  run->add_option("--trace", options->trace, "Write the per-step trace CSV here");
  run->add_option("--out", options->out, "Write DIR/<scenario>-<controller>.json here");
  run->callback([options] { Run(*options); });
}

}  // namespace eodbench
