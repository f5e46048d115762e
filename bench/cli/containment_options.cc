// --run-timeout and --isolate, on the verbs that run control laws (bench/catalog/run_guard.h,
// bench/runner/isolation.h).
#include <cstdint>

#include "bench/catalog/run_guard.h"
#include "bench/cli/commands.h"

namespace eodbench {
namespace {

std::optional<bool> isolate_flag;

}  // namespace

void AddContainmentOptions(CLI::App& verb) {
  verb.add_option_function<double>(
          "--run-timeout", [](double seconds) { SetRunTimeout(seconds); },
          "Wall-clock seconds a run may take before it counts as timed out (default: "
          "max(10, 2 x the run's simulated seconds); 0: no limit)")
      ->check(CLI::NonNegativeNumber);
  verb.add_flag_function(
      "--isolate,!--no-isolate", [](std::int64_t count) { isolate_flag = count > 0; },
      "Run the laws in child processes, so that one that crashes, exits or hangs is reported "
      "and not fatal (default: on when a plugin is loaded)");
}

std::optional<bool> IsolateFlag() { return isolate_flag; }

}  // namespace eodbench
