// eodbench tables / thresholds / check: the paper's tables and the CI regression gate.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "bench/catalog/control_laws.h"
#include "bench/cli/commands.h"
#include "bench/cli/params_option.h"
#include "bench/io/data_files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/io/output_set.h"
#include "bench/report/paper.h"
#include "bench/report/tables.h"
#include "bench/report/tables_markdown.h"
#include "bench/report/thresholds.h"
#include "bench/runner/experiment.h"
#include "bench/runner/job_pool.h"
#include "bench/runner/memory_budget.h"
#include "bench/tuning/protocol.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;

struct TablesArgs {
  fs::path out = "reports";
  int jobs = 0;
  std::vector<fs::path> scenarios;  // empty: DefaultSections
  std::vector<std::string> controllers;
  std::optional<fs::path> paper;  // empty: reports/paper.json here or in the data folder
  std::optional<fs::path> traces;
  std::vector<std::string> params;         // NAME=FILE
  std::optional<fs::path> params_set;      // an `eodbench protocol` --out folder
  std::optional<std::string> set_profile;  // its profile for the --scenarios section
  std::optional<fs::path> model;           // instead of every scenario's own
};

// --params-set DIR: each section runs every controller with the file DIR holds for the section's
// profile (ideal sections the ideal profile's, real-arm and precision sections the real-arm
// profile's); --params NAME=FILE still wins for its controller. InputError naming the missing
// entry or file before anything runs.
void UseProtocolSet(const TablesArgs& args, TablesOptions& options) {
  if (!args.params_set) {
    if (args.set_profile) {
      throw InputError("command line", "--params-profile",
                       "expected --params-set too: the protocol folder whose profile this names");
    }
    return;
  }
  if (args.set_profile && args.scenarios.empty()) {
    throw InputError("command line", "--params-profile",
                     "expected --scenarios too: the default sections take their profiles "
                     "themselves (ideal, real-arm, real-arm)");
  }
  const ProtocolSet set = ProtocolSet::Read(*args.params_set, "--params-set");
  for (TablesSection& section : options.sections) {
    if (!args.scenarios.empty()) {
      if (!args.set_profile) {
        throw InputError("command line", "--params-profile",
                         "expected the profile whose gains the --scenarios run with (one of " +
                             JoinNames(set.Profiles()) + " in " +
                             (*args.params_set / "protocol.json").string() + ")");
      }
      const std::vector<std::string> profiles = set.Profiles();
      if (std::find(profiles.begin(), profiles.end(), *args.set_profile) == profiles.end()) {
        throw InputError("command line", "--params-profile",
                         "'" + *args.set_profile + "' is not a profile of " +
                             (*args.params_set / "protocol.json").string() + "; expected one of " +
                             JoinNames(profiles));
      }
      section.profile = *args.set_profile;
    }
    for (const std::string& name : options.controllers) {
      if (options.params.count(name) != 0) continue;  // --params wins: its file, everywhere
      section.params[name] = {"protocol:" + section.profile, set.File(section.profile, name)};
    }
  }
}

// Two controllers of one name would overwrite each other's results.
void CheckUniqueControllers(const std::vector<std::string>& controllers) {
  for (size_t i = 0; i < controllers.size(); ++i) {
    if (std::find(controllers.begin(), controllers.begin() + i, controllers[i]) !=
        controllers.begin() + i) {
      throw InputError("command line", "--controllers",
                       "'" + controllers[i] + "' is given twice; expected each controller once");
    }
  }
}

void WriteTables(const TablesArgs& args) {
  // Everything is read and checked before anything runs: the paper, every scenario with every
  // controller (its overrides included), the output paths, and the memory of the runs.
  const fs::path paper_path = args.paper.value_or(HereOrDataFile("reports/paper.json"));
  const PaperTables paper = ReadPaperTables(paper_path);
  TablesOptions options;
  options.controllers = args.controllers;
  if (options.controllers.empty()) {
    options.controllers = ClosedLoopLawNames();
  }
  CheckUniqueControllers(options.controllers);
  options.params = ParamsByController(args.params);
  std::vector<fs::path> scenario_files;
  if (args.scenarios.empty()) {
    options.sections = DefaultSections(HereOrDataFolder("scenarios"));
  } else {
    options.sections = {{"Scenarios", SectionKind::kPaper, args.scenarios}};
  }
  for (const TablesSection& section : options.sections) {
    scenario_files.insert(scenario_files.end(), section.scenarios.begin(), section.scenarios.end());
  }
  UseProtocolSet(args, options);

  OutputSet outputs;
  outputs.AddInput(paper_path);
  for (const auto& [name, file] : options.params) outputs.AddInput(file);
  for (const TablesSection& section : options.sections) {
    for (const auto& [name, source] : section.params) {
      if (source.file) outputs.AddInput(*source.file);
    }
  }
  const size_t runs = scenario_files.size() * options.controllers.size();
  const int threads = JobThreads(args.jobs, runs);
  std::vector<PreparedScenario> prepared;
  for (const fs::path& path : scenario_files) {
    prepared.push_back(PrepareScenario(path, args.model));
    outputs.AddInput(path);
    outputs.AddInput(prepared.back().scenario.model);
  }
  // Given scenarios make a paper section when each stands for one of the paper's experiments,
  // else a precision section.
  if (!args.scenarios.empty()) {
    const bool all_paper = std::all_of(
        prepared.begin(), prepared.end(),
        [&](const PreparedScenario& p) { return paper.Find(p.scenario.paper) != nullptr; });
    if (!all_paper) options.sections.front().kind = SectionKind::kPrecision;
  }
  outputs.AddFolder(args.out, "--out");
  const size_t json_file = outputs.AddFile(args.out / "tables.json", "--out");
  const size_t markdown_file = outputs.AddFile(args.out / "tables.md", "--out");
  const size_t timing_file = outputs.AddFile(args.out / "timing.json", "--out");
  if (args.traces) {
    outputs.AddFolder(*args.traces, "--traces");
    for (const PreparedScenario& p : prepared) {
      for (const std::string& name : options.controllers) {
        outputs.AddFile(*args.traces / (p.scenario.name + "-" + name + ".csv"), "--traces");
      }
    }
  }
  // Every controller builds on every scenario, and the runs of `threads` jobs fit in memory at
  // once (a finished run keeps only its metrics).
  for (size_t s = 0, k = 0; s < options.sections.size(); ++s) {
    for (size_t n = 0; n < options.sections[s].scenarios.size(); ++n, ++k) {
      for (const std::string& name : options.controllers) {
        MakeRunPlan(prepared[k],
                    {.law = name,
                     .params_file = SectionParams(options, options.sections[s], name).file,
                     .csv_trace = args.traces.has_value(),
                     .runs_at_once = std::min<int>(threads, static_cast<int>(runs)),
                     .budget_flag = "--jobs"});
      }
    }
  }

  options.jobs = args.jobs;
  // BuildTables writes each trace as its run ends: into a staging folder, moved into place
  // with the rest of the set.
  if (args.traces) options.traces = outputs.StagingFolder(*args.traces);
  const Tables tables = Translate<MujocoError>(
      MujocoStoppedInOneOfTheScenarios(), [&] { return BuildTables(options, paper, prepared); });
  // Wall clock goes to timing.json, apart, so that tables.json is reproducible.
  outputs.Put(json_file, TablesJson(tables).dump(2) + "\n");
  outputs.Put(markdown_file, TablesMarkdown(tables));
  outputs.Put(timing_file, TimingJson(tables).dump(2) + "\n");
  outputs.Commit();

  std::string threads_used =
      std::to_string(tables.jobs) + (tables.jobs == 1 ? " thread" : " threads");
  if (args.jobs > tables.jobs) {
    threads_used += " (--jobs " + std::to_string(args.jobs) + " asks for more than the " +
                    std::to_string(runs) + (runs == 1 ? " run" : " runs") + ")";
  }
  std::cout << "wrote " << (args.out / "tables.json").string() << ", tables.md and timing.json"
            << (args.traces ? " and the traces" : "") << " (" << FormatExact(tables.physics_steps)
            << " physics steps on " << threads_used << " in " << FormatFixed(tables.wall_seconds, 2)
            << " s)\n";
  for (const SectionResult& section : tables.sections) {
    std::cout << section.title << ":\n";
    for (const ClaimVerdict& claim : section.claims) {
      std::cout << (!claim.holds   ? "  n/a   "
                    : *claim.holds ? "  holds "
                                   : "  FAILS ")
                << claim.text << "\n";
    }
  }
}

}  // namespace

void AddTablesCommand(CLI::App& app) {
  auto args = std::make_shared<TablesArgs>();
  CLI::App* tables = app.add_subcommand("tables",
                                        "Every experiment x every controller; writes tables.json, "
                                        "tables.md and timing.json beside the paper's values");
  tables->add_option("--out", args->out, "Output folder")->capture_default_str();
  tables
      ->add_option(
          "--jobs", args->jobs,
          "Worker threads (default: all cores, at most one per run); results do not depend on it")
      ->check(CLI::Range(0, 256));
  tables->add_option(
      "--scenarios", args->scenarios,
      "Scenario files, in report order, as one section (their names must differ; "
      "default: scenarios/exp1-3, scenarios/real-arm/exp1-3 and scenarios/precision/*, "
      "here or in the data folder)");
  tables->add_option("--controllers", args->controllers,
                     "Controllers (default: every registered control law)");
  tables->add_option(
      "--paper", args->paper,
      "The paper's values (default: reports/paper.json, here or in the data folder)");
  tables->add_option("--traces", args->traces, "Also write every run's trace CSV into this folder");
  tables->add_option("--model", args->model,
                     "MJCF to simulate in every scenario instead of its \"model\"");
  AddParamsOption(*tables, args->params, "applied in every scenario");
  tables->add_option(
      "--params-set", args->params_set,
      "DIR: the --out folder of eodbench protocol; each section runs every controller with the "
      "gains tuned on its own plant (ideal sections: DIR/ideal/, real-arm and precision "
      "sections: DIR/real-arm/); --params NAME=FILE still wins for NAME");
  tables->add_option("--params-profile", args->set_profile,
                     "With --params-set and --scenarios: the profile of DIR whose gains the "
                     "--scenarios run with");
  tables->callback([args] { WriteTables(*args); });

  struct ThresholdsArgs {
    fs::path results = "reports/tables.json";
    fs::path out = "reports/thresholds.json";
    ThresholdRule rule;
    std::vector<std::string> controllers;
    bool merge = false;
  };
  auto th = std::make_shared<ThresholdsArgs>();
  CLI::App* make = app.add_subcommand(
      "thresholds", "Derive regression thresholds from measured tables (reports/README.md)");
  make->add_option("--results", th->results, "tables.json to derive from")->capture_default_str();
  make->add_option("--out", th->out, "thresholds file to write")->capture_default_str();
  // Checked by MakeThresholds: CLI::Range lets NaN through.
  make->add_option("--relative", th->rule.relative, "Relative margin, in [0, 10]")
      ->capture_default_str();
  make->add_option("--controllers", th->controllers,
                   "Only these controllers' bounds (default: every controller of the results)");
  make->add_flag("--merge", th->merge,
                 "Put the --controllers' bounds into the existing --out file, replacing theirs and "
                 "leaving every other controller's as it is");
  make->callback([th] {
    if (th->merge && th->controllers.empty()) {
      throw InputError("command line", "--merge",
                       "expected --controllers too: the controllers whose bounds to put into " +
                           th->out.string());
    }
    CheckUniqueControllers(th->controllers);
    OutputSet outputs;
    outputs.AddInput(th->results);
    nlohmann::json existing;
    if (th->merge) existing = ReadJsonFile(th->out);  // read before the output replaces it
    const size_t file = outputs.AddFile(th->out, "--out");
    nlohmann::json thresholds =
        MakeThresholds(ReadJsonFile(th->results), th->rule, th->results.string());
    if (!th->controllers.empty())
      thresholds = SelectControllers(thresholds, th->controllers, "--controllers");
    if (th->merge)
      thresholds = MergeThresholds(existing, thresholds, th->controllers, th->out.string());
    outputs.Put(file, thresholds.dump(2) + "\n");
    outputs.Commit();
    (outputs.WritesToStdout() ? std::cerr : std::cout)
        << (th->merge ? "merged into " : "wrote ") << th->out.string() << "\n";
  });

  struct CheckArgs {
    fs::path thresholds;
    fs::path results = "reports/tables.json";
    bool require_all = false;
  };
  auto ch = std::make_shared<CheckArgs>();
  CLI::App* check = app.add_subcommand(
      "check", "Exit 1 and list every metric over its threshold, and every bound without a result");
  check->add_option("--thresholds", ch->thresholds, "Thresholds JSON")->required();
  check->add_option("--results", ch->results, "tables.json to check")->capture_default_str();
  check->add_flag("--require-all", ch->require_all,
                  "Also fail (exit 1) when a run of the results has no thresholds (they are listed "
                  "either way)");
  check->callback([ch] {
    // No outputs: nothing to check but the inputs.
    const nlohmann::json thresholds = ReadJsonFile(ch->thresholds);
    const nlohmann::json tables = ReadJsonFile(ch->results);
    const std::vector<std::string> failures =
        CheckThresholds(thresholds, tables, ch->thresholds.string(), ch->results.string());
    const std::vector<std::string> ungated =
        UngatedRuns(thresholds, tables, ch->thresholds.string(), ch->results.string());
    std::string report;
    if (!ungated.empty()) {
      report = "check: " + std::to_string(ungated.size()) +
               " run(s) without thresholds, not checked" +
               (ch->require_all ? " (--require-all: a failure)" : "") + ":";
      for (const std::string& u : ungated) report += "\n  " + u;
      report += "\n  (eodbench thresholds --controllers NAME --merge adds a controller's bounds)\n";
    }
    if (failures.empty()) {
      report += ungated.empty() ? "check: every metric within its threshold"
                                : "check: every thresholded metric within its threshold";
      if (ch->require_all && !ungated.empty()) throw CheckFailed(report);
      std::cout << report << "\n";
      return;
    }
    report += "check: " + std::to_string(failures.size()) + " failure(s):";
    for (const std::string& f : failures) report += "\n  " + f;
    throw CheckFailed(report);
  });
}

}  // namespace eodbench
