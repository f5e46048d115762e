#ifndef EODBENCH_BENCH_RUNNER_CONTROLLER_SETUP_H_
#define EODBENCH_BENCH_RUNNER_CONTROLLER_SETUP_H_

#include <filesystem>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bench/catalog/control_laws.h"
#include "bench/scenario/scenario.h"

namespace eodbench {

// The one JSON mapping of controller parameters, used to read scenario overrides and
// --params files and to write reports: {"name": scalar or [q1, q2, q3], ...}.
nlohmann::json ParametersToJson(const ParameterList& parameters);

// Applies `overrides` onto `parameters`. Unknown names (listing the known ones), wrong
// shapes and values outside a parameter's range are InputErrors naming `file` and
// `path.name`.
void ApplyOverrides(ParameterList& parameters, const nlohmann::json& overrides,
                    const std::string& file, const std::string& path);

// The parameters `name` runs with on `scenario`: its defaults, then the scenario's
// "controllers"."<name>" overrides, then `params_file` (a flat mapping). InputError for an
// unknown parameter or a bad value.
ParameterList ResolveParameters(const LawEntry& entry, const Scenario& scenario,
                                const std::optional<std::filesystem::path>& params_file);

// Every key of the scenario's "controllers" must name a closed-loop law of the catalog (a typo
// would otherwise be ignored silently); InputError naming "controllers.<key>" if not.
void CheckScenarioOverrides(const Scenario& scenario);

// `name`'s catalog entry; InputError naming `flag` and listing the valid names if there is none.
const LawEntry& CatalogEntryOrThrow(const std::string& name, const std::string& flag);

// `name`'s entry for a verb that runs only closed-loop laws (not one that plays a voltage
// schedule): InputError naming `flag` and listing the closed-loop laws, with the reason for a
// schedule law.
const LawEntry& ClosedLoopEntryOrThrow(const std::string& name, const std::string& flag);

// The parameter files of a verb's --params NAME=FILE (bench/cli/params_option.h), checked
// against `controllers`, the laws the verb runs, before anything runs: a NAME that is no law is
// UnknownControllerText's error, one the verb does not run is "'NAME' is not one of <run>
// (<controllers>); <how_to_add>", both naming "--params NAME=FILE". The files' own contents
// (an unknown parameter, a value out of range) are MakeRunPlan's to check.
void CheckParamsInRun(const std::map<std::string, std::filesystem::path>& params,
                      std::span<const std::string> controllers, const std::string& run,
                      const std::string& how_to_add);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RUNNER_CONTROLLER_SETUP_H_
