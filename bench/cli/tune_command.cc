// eodbench tune: the documented tuning procedure (controllers/README.md, "Tuning").
#include <cmath>
#include <cstdio>
#include <iostream>

#include "bench/cli/commands.h"
#include "bench/cli/tuning_progress.h"
#include "bench/io/data_files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/io/output_set.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/memory_budget.h"
#include "bench/tuning/box_overrides.h"
#include "bench/tuning/protocol.h"
#include "bench/tuning/tuner.h"

namespace eodbench {
namespace {

// "NAME=VALUE" -> {NAME, VALUE}; InputError naming `flag` and the form expected.
std::pair<std::string, std::string> SplitAssignment(const std::string& item,
                                                    const std::string& flag,
                                                    const std::string& form) {
  const size_t eq = item.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
    throw InputError("command line", flag, "expected " + form + ", got '" + item + "'");
  }
  return {item.substr(0, eq), item.substr(eq + 1)};
}

// `text` as a finite number, else an InputError that gives it as typed and, for a parameter
// of the law, its range (a NaN would become JSON null, and "got null" says nothing).
nlohmann::json NumberText(const std::string& text, const std::string& flag, const std::string& item,
                          const Parameter* parameter) {
  size_t used = 0;
  double x = 0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(x)) {
    const std::string range =
        parameter != nullptr ? " in " + FormatRange(parameter->min, parameter->max, parameter->unit)
                             : " (finite)";
    throw InputError("command line", flag,
                     "expected a number" + range + ", got '" + text + "' in '" + item + "'");
  }
  return x;
}

// The box `tune` searches: the law's own, then --box FILE, then each --bound and --start.
TuningBox SearchBox(const LawEntry& entry, const ParameterList& parameters,
                    const std::optional<std::filesystem::path>& box_file,
                    const std::vector<std::string>& bounds,
                    const std::vector<std::string>& starts) {
  TuningBox box = entry.tuning;
  if (box_file)
    box = OverrideTuningBox(box, ReadJsonFile(*box_file), box_file->string(), parameters);
  nlohmann::json cli = nlohmann::json::object();
  for (const std::string& item : bounds) {
    const auto [name, range] = SplitAssignment(item, "--bound", "NAME=LOWER:UPPER");
    const size_t colon = range.find(':');
    if (colon == std::string::npos) {
      throw InputError("command line", "--bound", "expected NAME=LOWER:UPPER, got '" + item + "'");
    }
    const Parameter* p = FindParameter(parameters, name);
    cli[name]["lower"] = NumberText(range.substr(0, colon), "--bound", item, p);
    cli[name]["upper"] = NumberText(range.substr(colon + 1), "--bound", item, p);
  }
  for (const std::string& item : starts) {
    const auto [name, value] = SplitAssignment(item, "--start", "NAME=VALUE");
    cli[name]["start"] = NumberText(value, "--start", item, FindParameter(parameters, name));
  }
  if (!cli.empty())
    box = OverrideTuningBox(box, cli, "command line (--bound, --start)", parameters);
  return box;
}

}  // namespace

void AddTuneCommand(CLI::App& app) {
  struct Args {
    std::string controller;
    std::filesystem::path scenario = "scenarios/exp1.json";
    TuningOptions options;
    std::optional<std::filesystem::path> params;
    std::optional<std::filesystem::path> out;
    std::optional<std::filesystem::path> box;
    std::optional<std::filesystem::path> model;
    std::vector<std::string> bounds;
    std::vector<std::string> starts;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* tune = app.add_subcommand(
      "tune", "Tune a controller's gains by the common procedure (seeded Nelder-Mead on exp1)");
  tune->add_option("--controller", args->controller,
                   "A control law of the catalog: " + CatalogNames())
      ->required();
  CLI::Option* scenario_option =
      tune->add_option("--scenario", args->scenario, "Scenario to tune on")->capture_default_str();
  tune->add_option("--budget", args->options.budget, "Simulations")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  tune->add_option("--seed", args->options.seed, "Search seed")->capture_default_str();
  tune->add_option("--params", args->params,
                   "JSON file of parameter overrides to start from (as for run --params)");
  tune->add_option("--out", args->out, "Write the tuned parameters (a --params file) here");
  tune->add_option("--model", args->model, "MJCF to simulate instead of the scenario's \"model\"");
  tune->add_option("--box", args->box,
                   "JSON file changing the tuning box: {\"kp\": {\"lower\": 10, \"upper\": 5000, "
                   "\"start\": 400, \"log\": true}, ...}; a parameter not in the box joins it "
                   "with lower, upper and start");
  tune->add_option("--bound", args->bounds,
                   "NAME=LOWER:UPPER: that parameter's box (after --box); repeatable");
  tune->add_option("--start", args->starts,
                   "NAME=VALUE: where the search of that parameter starts; repeatable");
  tune->add_flag("--quiet", args->quiet,
                 "No progress lines on stderr (evaluation k of N and the best J so far, about one "
                 "a second); the warnings are printed still");
  tune->callback([args, scenario_option] {
    // The default is eodbench's own exp1, wherever eodbench runs from (data_files.h).
    if (scenario_option->count() == 0) args->scenario = HereOrDataFile(args->scenario);
    // Everything is read and checked before the first simulation: the inputs, the output
    // path, the memory of one run (the runs come one after another).
    const PreparedScenario prepared = PrepareScenario(args->scenario, args->model);
    const Scenario& scenario = prepared.scenario;
    const LawEntry& entry = CatalogEntryOrThrow(args->controller, "--controller");
    // A law without a box (replay plays a schedule) is refused for that, with the laws that
    // can be tuned, not for a missing schedule it would not use.
    if (entry.needs_schedule || entry.tuning.empty()) {
      throw InputError("command line", "--controller",
                       "'" + entry.law.name +
                           "' has no tuning box: nothing to tune; expected one of " +
                           JoinNames(TunableLawNames()));
    }
    const RunPlan start =
        MakeRunPlan(prepared, {.law = entry.law.name, .params_file = args->params});
    args->options.box = SearchBox(entry, start.parameters, args->box, args->bounds, args->starts);
    OutputSet outputs;
    for (const auto& input :
         {std::optional(args->scenario), std::optional(scenario.model), args->params, args->box}) {
      if (input) outputs.AddInput(*input);
    }
    std::optional<size_t> out;
    if (args->out) out = outputs.AddFile(*args->out, "--out");
    if (!args->quiet) {
      args->options.progress =
          TuningProgressLines("tune: " + entry.law.name + " on " + scenario.name);
    }
    const TuningResult r =
        Translate<MujocoError>(MujocoStopped(scenario.file, scenario.model),
                               [&] { return Tune(prepared, start, args->options); });
    nlohmann::json tuned = nlohmann::json::object();
    nlohmann::json box = nlohmann::json::array();
    for (const TunedParameter& t : *args->options.box) {
      tuned[t.name] = FindParameter(r.parameters, t.name)->value[0];
      box.push_back({{"name", t.name},
                     {"lower", t.lower},
                     {"upper", t.upper},
                     {"log", t.log},
                     {"start", t.start}});
    }
    const std::vector<std::string> warnings = TuningWarnings(r, *args->options.box);
    nlohmann::json report = {{"controller", entry.law.name},
                             {"scenario", prepared.scenario.name},
                             {"budget", args->options.budget},
                             {"seed", args->options.seed},
                             {"chattering_weight", args->options.chattering_weight},
                             {"evaluations", r.evaluations},
                             {"restarts", r.restarts},
                             {"objective_at_defaults", r.default_objective},
                             {"objective_best", r.best_objective},
                             {"iae", r.best_iae},
                             {"chattering", r.best_chattering},
                             {"box", box},
                             {"tuned", tuned},
                             {"warnings", warnings}};
    if (out) {
      outputs.Put(*out, tuned.dump(2) + "\n");
      outputs.Commit();
    }
    // The report is tune's answer on stdout (checked in main); on stderr if --out is stdout.
    (outputs.WritesToStdout() ? std::cerr : std::cout) << report.dump(2) << "\n";
    for (const std::string& w : warnings) std::cerr << "tune: warning: " << w << "\n";
  });
}

}  // namespace eodbench
