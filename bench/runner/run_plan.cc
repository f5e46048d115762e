#include "bench/runner/run_plan.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bench/catalog/plugins.h"
#include "bench/io/input_error.h"
#include "bench/runner/controller_setup.h"

namespace eodbench {
namespace {

// Where a law came from, for a message about it: its plugin's library, or the catalog.
std::string LawSource(const std::string& law) {
  for (const LoadedPlugin& plugin : LoadedPlugins()) {
    for (const std::string& name : plugin.laws) {
      if (name == law) return plugin.library.string();
    }
  }
  return "the built-in catalog";
}

// The names of the laws built from a schedule, joined by " or ".
std::string ScheduleLawNames() {
  std::string names;
  for (const LawEntry& entry : Catalog()) {
    if (entry.needs_schedule) names += (names.empty() ? "" : " or ") + entry.law.name;
  }
  return names;
}

}  // namespace

RunPlan MakeRunPlan(const PreparedScenario& prepared, const ControllerRequest& request) {
  return MakeRunPlan(prepared.scenario, prepared.Context(), request);
}

RunPlan MakeRunPlan(const Scenario& scenario, const ControllerContext& base_context,
                    const ControllerRequest& request) {
  CheckScenarioOverrides(scenario);
  const LawEntry& entry = CatalogEntryOrThrow(request.law, "--controller");
  const std::string& name = entry.law.name;
  if (entry.needs_schedule && request.params_file) {
    throw InputError("command line", "--params",
                     "the " + name +
                         " controller has no parameters; its schedule comes from "
                         "--voltages or the scenario's \"voltages\"");
  }
  if (entry.needs_schedule && request.overrides != nullptr && !request.overrides->empty()) {
    throw InputError(request.overrides_file, request.overrides_field,
                     "the " + name + " controller has no parameters; expected none, got " +
                         request.overrides->dump());
  }
  if (!entry.needs_schedule && request.voltages_file) {
    throw InputError(
        "command line", "--voltages",
        "only --controller " + ScheduleLawNames() + " takes a voltage schedule, not " + name);
  }
  RunPlan plan;
  plan.name = name;
  plan.entry = &entry;
  ControllerContext context = base_context;
  std::vector<VoltageRow> schedule;
  // The file the parameters (or the schedule) last came from, for the factory's errors.
  std::string source = scenario.file;
  if (entry.needs_schedule) {
    schedule = request.voltages_file ? ReadVoltageCsv(*request.voltages_file) : scenario.voltages;
    if (request.voltages_file) source = request.voltages_file->string();
    if (schedule.empty()) {
      throw InputError(scenario.file, "voltages",
                       "the " + name +
                           " controller needs a schedule: --voltages FILE.csv or a "
                           "\"voltages\" array in the scenario");
    }
    context.schedule = schedule;
  } else {
    plan.parameters = ResolveParameters(entry, scenario, request.params_file);
    if (request.params_file) source = request.params_file->string();
    if (request.overrides != nullptr) {
      ApplyOverrides(plan.parameters, *request.overrides, request.overrides_file,
                     request.overrides_field);
      source = request.overrides_file;
    }
  }
  plan.controller = Translate<std::invalid_argument>(
      {source, entry.needs_schedule ? "voltages" : "controllers." + name, ""},
      [&] { return entry.law.make(plan.parameters, context); });
  // Each signal heads a trace column `<law>.<name>[<unit>]` (TraceCsv): a plugin's table is
  // checked here, where every command builds its controllers.
  if (const std::string problem = SignalTableProblem(plan.controller->Signals());
      !problem.empty()) {
    throw InputError(LawSource(name), "law '" + name + "'",
                     problem + " (`eodbench conform` checks a law's signals)");
  }
  plan.memory = EstimateRunMemory(scenario, plan.controller->Signals().size(), request.csv_trace);
  CheckMemoryBudget(scenario, plan.memory, request.runs_at_once, request.budget_flag);
  return plan;
}

}  // namespace eodbench
