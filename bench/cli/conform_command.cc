// eodbench conform: the controller contract (controllers/conformance/conformance.h) checked
// on control laws, by default those of the plugins loaded with --plugin.
#include <iostream>

#include "bench/catalog/control_laws.h"
#include "bench/catalog/plugins.h"
#include "bench/cli/commands.h"
#include "bench/io/data_files.h"
#include "bench/io/input_error.h"
#include "bench/plant/mujoco_model.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/experiment.h"
#include "controllers/conformance/conformance.h"

namespace eodbench {

void AddConformCommand(CLI::App& app) {
  struct Args {
    std::vector<std::string> controllers;
    std::optional<std::filesystem::path> model;
    double period = 0.01;
  };
  auto args = std::make_shared<Args>();
  CLI::App* conform = app.add_subcommand(
      "conform",
      "Check control laws against the controller contract (default: the plugins' "
      "laws, else every law); prints a pass/fail table, exit 1 if any check fails");
  conform->add_option("--controller", args->controllers, "Laws to check (repeatable)");
  conform->add_option("--model", args->model,
                      "MJCF of the nominal model (default: models/eod3.xml)");
  conform->add_option("--period", args->period, "Control period, s")->check(CLI::Range(1e-4, 1.0));
  conform->callback([args] {
    std::vector<std::string> names = args->controllers;
    if (names.empty()) {
      for (const LoadedPlugin& p : LoadedPlugins())
        names.insert(names.end(), p.laws.begin(), p.laws.end());
    }
    if (names.empty()) {
      names = ClosedLoopLawNames();
    }
    const std::optional<std::filesystem::path> model_file =
        args->model ? args->model : FindDataFile("models/eod3.xml");
    if (!model_file) throw InputError("--model", "", "models/eod3.xml not found; give --model");
    const ModelPtr model = LoadModel(*model_file);
    const NominalModel nominal(ControllerView(*model));
    const ControllerContext context{&nominal, args->period};
    // Every name is checked before the table's header is printed, so that a refused name
    // leaves nothing on stdout.
    for (const std::string& name : names) ClosedLoopEntryOrThrow(name, "--controller");
    int failures = 0;
    std::cout << "conform: " << names.size() << (names.size() == 1 ? " law" : " laws") << ", "
              << ConformanceChecks().size() << " checks each\n\n| law | check | result | detail |\n"
              << "|---|---|---|---|\n";
    for (const std::string& name : names) {
      const LawEntry& entry = CatalogEntryOrThrow(name, "--controller");
      for (const ConformanceResult& r : CheckConformance(entry.law, context)) {
        failures += r.passed ? 0 : 1;
        std::cout << "| " << name << " | " << r.check << " | " << (r.passed ? "pass" : "FAIL")
                  << " | " << r.detail << " |\n";
      }
    }
    std::cout << "\n";
    if (failures > 0) {
      throw CheckFailed("conform: " + std::to_string(failures) + " check(s) failed");
    }
    std::cout << "conform: every check passed\n";
  });
}

}  // namespace eodbench
