// eodbench tables / thresholds / check: the paper's tables and the CI regression gate.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "bench/catalog/control_laws.h"
#include "bench/cli/commands.h"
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
#include "bench/runner/data_files.h"
#include "bench/runner/memory_budget.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;

struct TablesArgs {
  fs::path out = "reports";
  int jobs = 0;
  std::vector<fs::path> scenarios;  // empty: DefaultSections
  std::vector<std::string> controllers;
  std::optional<fs::path> paper;    // empty: reports/paper.json here or in the data folder
  std::optional<fs::path> traces;
};

// `relative` in the current folder if it is there, else in eodbench's data folder (an installed
// eodbench run from anywhere), else as given, for the error message to name.
fs::path HereOrData(const fs::path& relative) {
  if (fs::exists(relative)) return relative;
  return FindDataFile(relative).value_or(relative);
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
  const fs::path paper_path = args.paper.value_or(HereOrData("reports/paper.json"));
  const PaperTables paper = ReadPaperTables(paper_path);
  TablesOptions options;
  options.controllers = args.controllers;
  if (options.controllers.empty()) {
    for (const ControlLawEntry& entry : Catalog()) options.controllers.push_back(entry.law.name);
  }
  CheckUniqueControllers(options.controllers);
  std::vector<fs::path> scenario_files;
  if (args.scenarios.empty()) {
    options.sections = DefaultSections(HereOrData("scenarios"));
  } else {
    options.sections = {{"Scenarios", SectionKind::kPaper, args.scenarios}};
  }
  for (const TablesSection& section : options.sections) {
    scenario_files.insert(scenario_files.end(), section.scenarios.begin(), section.scenarios.end());
  }

  OutputSet outputs;
  outputs.AddInput(paper_path);
  const size_t runs = scenario_files.size() * options.controllers.size();
  const int threads = JobThreads(args.jobs, runs);
  RunMemory largest;
  const Scenario* largest_scenario = nullptr;
  std::vector<PreparedScenario> prepared;
  prepared.reserve(scenario_files.size());  // largest_scenario points into it
  for (const fs::path& path : scenario_files) {
    prepared.push_back(PrepareScenario(path));
    const Scenario& scenario = prepared.back().scenario;
    outputs.AddInput(path);
    outputs.AddInput(scenario.model);
    for (const std::string& name : options.controllers) {
      const BuiltController built = BuildController(name, scenario, prepared.back().Context(), {}, {});
      const RunMemory m = EstimateRunMemory(scenario, built.controller->SignalNames().size(),
                                            args.traces.has_value());
      if (largest_scenario == nullptr || m.total() > largest.total()) {
        largest = m;
        largest_scenario = &prepared.back().scenario;
      }
    }
  }
  // Given scenarios make a paper section when each stands for one of the paper's experiments,
  // else a precision section.
  if (!args.scenarios.empty()) {
    const bool all_paper = std::all_of(prepared.begin(), prepared.end(), [&](const PreparedScenario& p) {
      return paper.Find(p.scenario.paper) != nullptr;
    });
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
  // The runs of `threads` jobs are in memory at once (a finished run keeps only its metrics).
  CheckMemoryBudget(*largest_scenario, largest, std::min<int>(threads, static_cast<int>(runs)), "--jobs");

  options.jobs = args.jobs;
  // BuildTables writes each trace as its run ends: into a staging folder, moved into place
  // with the rest of the set.
  if (args.traces) options.traces = outputs.StagingFolder(*args.traces);
  Tables tables;
  try {
    tables = BuildTables(options, paper, prepared);
  } catch (const MujocoError& e) {
    throw InputError("command line", "--scenarios",
                     std::string("MuJoCo stopped the simulation of one of the scenarios' models: ") + e.what());
  }
  // Wall clock goes to timing.json, apart, so that tables.json is reproducible.
  outputs.Put(json_file, TablesJson(tables).dump(2) + "\n");
  outputs.Put(markdown_file, TablesMarkdown(tables));
  outputs.Put(timing_file, TimingJson(tables).dump(2) + "\n");
  outputs.Commit();

  std::string threads_used = std::to_string(tables.jobs) + (tables.jobs == 1 ? " thread" : " threads");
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
      std::cout << (!claim.holds ? "  n/a   " : *claim.holds ? "  holds " : "  FAILS ")
                << claim.text << "\n";
    }
  }
}

}  // namespace

void AddTablesCommand(CLI::App& app) {
  auto args = std::make_shared<TablesArgs>();
  CLI::App* tables = app.add_subcommand(
      "tables", "Every experiment x every controller; writes tables.json, tables.md and timing.json beside the paper's values");
  tables->add_option("--out", args->out, "Output folder")->capture_default_str();
  tables->add_option("--jobs", args->jobs, "Worker threads (default: all cores, at most one per run); results do not depend on it")
      ->check(CLI::Range(0, 256));
  tables->add_option("--scenarios", args->scenarios,
                     "Scenario files, in report order, as one section (their names must differ; "
                     "default: scenarios/exp1-3, scenarios/real-arm/exp1-3 and scenarios/precision/*, "
                     "here or in the data folder)");
  tables->add_option("--controllers", args->controllers, "Controllers (default: every registered control law)");
  tables->add_option("--paper", args->paper, "The paper's values (default: reports/paper.json, here or in the data folder)");
  tables->add_option("--traces", args->traces, "Also write every run's trace CSV into this folder");
  tables->callback([args] { WriteTables(*args); });

  auto results = std::make_shared<fs::path>("reports/tables.json");
  auto out = std::make_shared<fs::path>("reports/thresholds.json");
  auto rule = std::make_shared<ThresholdRule>();
  CLI::App* make = app.add_subcommand("thresholds", "Derive regression thresholds from measured tables (reports/README.md)");
  make->add_option("--results", *results, "tables.json to derive from")->capture_default_str();
  make->add_option("--out", *out, "thresholds file to write")->capture_default_str();
  // Checked by MakeThresholds: CLI::Range lets NaN through.
  make->add_option("--relative", rule->relative, "Relative margin, in [0, 10]")->capture_default_str();
  make->callback([results, out, rule] {
    OutputSet outputs;
    outputs.AddInput(*results);
    const size_t file = outputs.AddFile(*out, "--out");
    const nlohmann::json thresholds = MakeThresholds(ReadJsonFile(*results), *rule, results->string());
    outputs.Put(file, thresholds.dump(2) + "\n");
    outputs.Commit();
    (outputs.WritesToStdout() ? std::cerr : std::cout) << "wrote " << out->string() << "\n";
  });

  auto thresholds_file = std::make_shared<fs::path>();
  auto check_results = std::make_shared<fs::path>("reports/tables.json");
  CLI::App* check = app.add_subcommand("check", "Exit 1 and list every metric over its threshold");
  check->add_option("--thresholds", *thresholds_file, "Thresholds JSON")->required();
  check->add_option("--results", *check_results, "tables.json to check")->capture_default_str();
  check->callback([thresholds_file, check_results] {
    // No outputs: nothing to check but the inputs.
    const nlohmann::json thresholds = ReadJsonFile(*thresholds_file);
    const nlohmann::json tables = ReadJsonFile(*check_results);
    const std::vector<std::string> failures =
        CheckThresholds(thresholds, tables, thresholds_file->string(), check_results->string());
    if (failures.empty()) {
      std::cout << "check: every metric within its threshold\n";
      return;
    }
    std::string message = "check: " + std::to_string(failures.size()) + " metric(s) over threshold:";
    for (const std::string& f : failures) message += "\n  " + f;
    throw CheckFailed(message);
  });
}

}  // namespace eodbench
