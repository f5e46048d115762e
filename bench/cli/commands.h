#ifndef EODBENCH_BENCH_CLI_COMMANDS_H_
#define EODBENCH_BENCH_CLI_COMMANDS_H_

#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "bench/io/input_error.h"

namespace eodbench {

// Thrown by a verb whose check failed (exit code 1); what() is printed as it is.
class CheckFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where a verb reports MuJoCo stopping a simulation (Translate<MujocoError>): of the model
// `model` of the scenario in `scenario_file`, or of one of the --scenarios' models.
inline InputWhere MujocoStopped(const std::string& scenario_file,
                                const std::filesystem::path& model) {
  return {scenario_file, "model", "MuJoCo stopped the simulation of " + model.string() + ": "};
}
inline InputWhere MujocoStoppedInOneOfTheScenarios() {
  return {"command line", "--scenarios",
          "MuJoCo stopped the simulation of one of the scenarios' models: "};
}

// Each verb of the `eodbench` binary registers itself on the app; main.cc lists them.
// A verb's callback throws InputError for bad input (exit 2) and CheckFailed for a failed
// check (exit 1); main.cc turns those into exit codes.
void AddRunCommand(CLI::App& app);
void AddMetricsCommand(CLI::App& app);
void AddTablesCommand(CLI::App& app);  // tables, thresholds, check
void AddTuneCommand(CLI::App& app);
void AddProtocolCommand(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddSweepCommand(CLI::App& app);  // sweep, merge
void AddConformCommand(CLI::App& app);
void AddSensitivityCommand(CLI::App& app);
void AddIdentifyCommand(CLI::App& app);
void AddCompareCommand(CLI::App& app);  // compare (bench/cli/compare_command.cc)

// --run-timeout SECONDS and --isolate / --no-isolate on a verb that runs control laws (run,
// tables, tune, conform, sweep): bench/cli/containment_options.cc. main() reads --isolate from
// argv itself, before the verb parses (ShouldWatchVerb); sweep reads IsolateFlag().
void AddContainmentOptions(CLI::App& verb);
// --isolate (true) or --no-isolate (false) as given; none when neither was.
std::optional<bool> IsolateFlag();

// Top-level flags that print a table and exit (throwing CLI::Success, which main.cc turns into
// exit 0) instead of running a verb.
void AddListEffectsFlag(CLI::App& app);  // --list-effects [--json] (bench/cli/list_command.cc)

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CLI_COMMANDS_H_
