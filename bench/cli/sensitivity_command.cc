// eodbench sensitivity: the real arm's imperfections one at a time (bench/sensitivity/README.md).
#include <charconv>
#include <filesystem>
#include <iostream>
#include <map>
#include <utility>

#include "bench/catalog/control_laws.h"
#include "bench/cli/commands.h"
#include "bench/cli/params_option.h"
#include "bench/io/data_files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/output_set.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/job_pool.h"
#include "bench/scenario/scenario.h"
#include "bench/sensitivity/report.h"
#include "bench/sensitivity/study.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCommandLine = "command line";

struct SensitivityArgs {
  fs::path out = "reports";
  int jobs = 0;
  std::vector<std::string> controllers;
  std::vector<std::string> effects;
  std::vector<std::string> levels;  // KEY=LOW:HIGH
  std::vector<std::string> params;  // NAME=FILE
  std::vector<fs::path> paper_scenarios;
  std::vector<fs::path> precision_scenarios;
};

double ParseLevelNumber(std::string_view text, const std::string& field,
                        const std::string& option) {
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size()) {
    throw InputError(kCommandLine, field,
                     "expected KEY=LOW:HIGH with two numbers, got '" + option + "'");
  }
  return v;
}

StudyOptions MakeOptions(const SensitivityArgs& args) {
  StudyOptions options;
  options.jobs = args.jobs;
  options.controllers = args.controllers;
  if (options.controllers.empty()) {
    options.controllers = ClosedLoopLawNames();
  }
  for (size_t i = 0; i < options.controllers.size(); ++i) {
    ClosedLoopEntryOrThrow(options.controllers[i], "--controllers");
    for (size_t k = 0; k < i; ++k) {
      if (options.controllers[k] == options.controllers[i]) {
        throw InputError(
            kCommandLine, "--controllers",
            "'" + options.controllers[i] + "' is given twice; expected each controller once");
      }
    }
  }
  options.params = ParamsByController(args.params);
  if (args.effects.empty()) {
    for (const EffectEntry& e : Effects()) options.effects.push_back(PriorLevels(e.effect));
  } else {
    for (const std::string& key : args.effects) {
      const Effect e = EffectOrThrow(key, kCommandLine, "--effects").effect;
      for (const EffectLevels& known : options.effects) {
        if (known.effect == e) {
          throw InputError(kCommandLine, "--effects",
                           "'" + key + "' is given twice; expected each effect once");
        }
      }
      options.effects.push_back(PriorLevels(e));
    }
  }
  std::vector<Effect> leveled;  // the effects a --level has been given for
  for (const std::string& level : args.levels) {
    const size_t eq = level.find('=');
    const size_t colon = level.find(':', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || colon == std::string::npos) {
      throw InputError(kCommandLine, "--level", "expected KEY=LOW:HIGH, got '" + level + "'");
    }
    const std::string key = level.substr(0, eq);
    const Effect e = EffectOrThrow(key, kCommandLine, "--level").effect;
    const std::string field = "--level " + key;
    const double low =
        ParseLevelNumber(std::string_view(level).substr(eq + 1, colon - eq - 1), field, level);
    const double high = ParseLevelNumber(std::string_view(level).substr(colon + 1), field, level);
    CheckLevel(e, low, kCommandLine, field + " (low)");
    CheckLevel(e, high, kCommandLine, field + " (high)");
    if (!(low < high)) {
      throw InputError(kCommandLine, "--level",
                       "got '" + level + "'; expected KEY=LOW:HIGH with LOW < HIGH");
    }
    if (std::find(leveled.begin(), leveled.end(), e) != leveled.end()) {
      throw InputError(kCommandLine, "--level",
                       "'" + key + "' is given twice; expected one --level per effect");
    }
    leveled.push_back(e);
    auto it = std::find_if(options.effects.begin(), options.effects.end(),
                           [&](const EffectLevels& l) { return l.effect == e; });
    if (it == options.effects.end()) {
      throw InputError(kCommandLine, "--level",
                       "'" + key + "' is not among --effects; expected one of the studied effects");
    }
    it->low = low;
    it->high = high;
  }
  if (args.paper_scenarios.empty() && args.precision_scenarios.empty()) {
    // The same suites as `eodbench tables`: the paper's experiments on the ideal plant (the
    // real-arm copies of them strip to the same plant) and the precision suite.
    bool paper_taken = false;
    for (const TablesSection& section : DefaultSections("scenarios")) {
      if (section.kind == SectionKind::kPaper && std::exchange(paper_taken, true)) continue;
      for (const fs::path& path : section.scenarios)
        options.scenarios.push_back({HereOrDataFile(path), section.kind});
    }
  } else {
    for (const fs::path& p : args.paper_scenarios)
      options.scenarios.push_back({p, SectionKind::kPaper});
    for (const fs::path& p : args.precision_scenarios)
      options.scenarios.push_back({p, SectionKind::kPrecision});
  }
  return options;
}

void WriteSensitivity(const SensitivityArgs& args) {
  const StudyOptions options = MakeOptions(args);
  OutputSet outputs;
  for (const StudyScenario& s : options.scenarios) {
    if (!fs::is_regular_file(s.path)) {
      throw InputError(s.path.string(), "", "expected a scenario file; there is none");
    }
    outputs.AddInput(s.path);
  }
  for (const auto& [name, file] : options.params) outputs.AddInput(file);
  outputs.AddFolder(args.out, "--out");
  const size_t json_file = outputs.AddFile(args.out / "sensitivity.json", "--out");
  const size_t markdown_file = outputs.AddFile(args.out / "sensitivity.md", "--out");
  const Study study =
      Translate<MujocoError>(MujocoStoppedInOneOfTheScenarios(), [&] { return RunStudy(options); });
  outputs.Put(json_file, StudyJson(study).dump(2) + "\n");
  outputs.Put(markdown_file, StudyMarkdown(study));
  outputs.Commit();
  std::cout << "wrote " << (args.out / "sensitivity.json").string() << " and sensitivity.md ("
            << study.runs.size() << " runs, " << FormatExact(study.physics_steps)
            << " physics steps on " << study.jobs << (study.jobs == 1 ? " thread" : " threads")
            << " in " << FormatFixed(study.wall_seconds, 1) << " s"
            << (study.failures.empty() ? ""
                                       : "; " + std::to_string(study.failures.size()) + " diverged")
            << ")\n";
}

}  // namespace

void AddSensitivityCommand(CLI::App& app) {
  auto args = std::make_shared<SensitivityArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sensitivity",
      "Each real-arm effect alone at both ends of its prior range, every controller, "
      "against the ideal plant; writes sensitivity.json and sensitivity.md");
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--jobs", args->jobs,
                  "Worker threads (default: all cores); results do not depend on it")
      ->check(CLI::Range(0, 256));
  cmd->add_option("--controllers", args->controllers,
                  "Controllers (default: every registered control law)")
      ->delimiter(',');
  cmd->add_option("--effects", args->effects,
                  "Effects to study (default: all; bench/sensitivity/README.md)")
      ->delimiter(',');
  cmd->add_option("--level", args->levels,
                  "KEY=LOW:HIGH: study effect KEY at these two levels instead of its prior "
                  "range; repeatable");
  AddParamsOption(*cmd, args->params,
                  "applied in every scenario on every plant (default: each controller's own: its "
                  "defaults, then the scenario's gains)");
  cmd->add_option("--paper-scenarios", args->paper_scenarios,
                  "Scenarios judged on rmse_10s and settling (default, with no scenario given: "
                  "scenarios/exp1-3)");
  cmd->add_option(
      "--precision-scenarios", args->precision_scenarios,
      "Scenarios judged on steady RMSE and limit cycle (default: scenarios/precision/*)");
  cmd->callback([args] { WriteSensitivity(*args); });
}

}  // namespace eodbench
