#ifndef EODBENCH_BENCH_RUNNER_RUN_PLAN_H_
#define EODBENCH_BENCH_RUNNER_RUN_PLAN_H_

#include <filesystem>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

#include "bench/catalog/control_laws.h"
#include "bench/runner/memory_budget.h"
#include "bench/runner/prepared_scenario.h"
#include "controllers/common/controller.h"

namespace eodbench {

// Which controller a command wants on a scenario, and where its parameters come from.
struct ControllerRequest {
  std::string law{};  // a name of the catalog (--controller)
  // A flat {"name": value} file (--params), applied after the scenario's gains.
  std::optional<std::filesystem::path> params_file{};
  // More overrides, applied last (a campaign entry's "params"); not owned, may be null.
  const nlohmann::json* overrides = nullptr;
  std::string overrides_file{};   // where `overrides` came from, for messages
  std::string overrides_field{};  // e.g. "controllers.pid-fast.params"
  // The voltage schedule of a law that needs one (--voltages); else the scenario's "voltages".
  std::optional<std::filesystem::path> voltages_file{};
  bool csv_trace = false;     // the run's trace will be written as CSV (memory)
  int runs_at_once = 1;       // runs of this size held at once (memory budget)
  std::string budget_flag{};  // what the user can change besides the scenario ("--jobs")
};

// A controller built for a scenario, and what it was built from.
struct RunPlan {
  std::string name{};
  std::unique_ptr<Controller> controller{};
  ParameterList parameters{};  // as used (empty for a law without parameters)
  RunMemory memory{};          // EstimateRunMemory of the run
  const LawEntry* entry = nullptr;
};

// The one way every command builds a controller. In order:
//  1. the law from the catalog (InputError naming --controller and the valid names);
//  2. its parameters: its defaults, then the scenario's "controllers"."<law>" gains, then
//     `params_file`, then `overrides` (ApplyOverrides: InputError naming the file and field);
//     a law that needs a schedule takes `voltages_file` or the scenario's "voltages" instead,
//     and no parameters;
//  3. the controller, from the law's factory (its std::invalid_argument becomes an InputError
//     naming the file its last parameters came from and "controllers.<law>");
//  4. its signals (SignalTableProblem: names, units, descriptions), which head the trace's
//     columns: a plugin's law with a blank or malformed unit is refused naming its library;
//  5. the memory budget: `runs_at_once` runs of this one's size must fit
//     (CheckMemoryBudget).
// Every error is an InputError; nothing else is caught.
RunPlan MakeRunPlan(const PreparedScenario& prepared, const ControllerRequest& request);
// The same with the controllers' context given (prepared.Context() above): for tests and fuzzers
// that have a nominal model but no compiled scenario.
RunPlan MakeRunPlan(const Scenario& scenario, const ControllerContext& context,
                    const ControllerRequest& request);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RUNNER_RUN_PLAN_H_
