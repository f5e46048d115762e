#ifndef EODBENCH_BENCH_RUNNER_CONTROLLER_SETUP_H_
#define EODBENCH_BENCH_RUNNER_CONTROLLER_SETUP_H_

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <optional>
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

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RUNNER_CONTROLLER_SETUP_H_
