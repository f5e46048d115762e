#include "bench/runner/controller_setup.h"

#include <algorithm>
#include <stdexcept>

#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"

namespace eodbench {

nlohmann::json ParametersToJson(const ParameterList& parameters) {
  nlohmann::json out = nlohmann::json::object();
  for (const Parameter& p : parameters) {
    out[p.name] = p.value.size() == 1 ? nlohmann::json(p.value[0]) : nlohmann::json(p.value);
  }
  return out;
}

void ApplyOverrides(ParameterList& parameters, const nlohmann::json& overrides,
                    const std::string& file, const std::string& path) {
  const std::string prefix = path.empty() ? "" : path + ".";
  if (!overrides.is_object()) {
    throw InputError(file, path.empty() ? "top level" : path,
                     "expected an object of parameter overrides, got " + Describe(overrides));
  }
  for (const auto& [key, value] : overrides.items()) {
    if (!key.empty() && key[0] == '$') continue;
    Parameter* target = nullptr;
    std::string known;
    for (Parameter& p : parameters) {
      if (p.name == key) target = &p;
      known += (known.empty() ? "" : ", ") + p.name;
    }
    const std::string field = prefix + key;
    if (target == nullptr) {
      throw InputError(file, field, "unknown parameter; known parameters are: " + known);
    }
    const std::string unit = target->unit;
    if (value.is_number()) {
      target->value = {CheckedNumber(value, file, field, target->min, target->max, unit)};
    } else if (target->per_joint && value.is_array() &&
               (value.size() == 1 || value.size() == static_cast<size_t>(kJoints))) {
      std::vector<double> v;
      for (size_t i = 0; i < value.size(); ++i) {
        v.push_back(CheckedNumber(value[i], file, field + "[" + std::to_string(i) + "]",
                                  target->min, target->max, unit));
      }
      target->value = std::move(v);
    } else {
      throw InputError(file, field,
                       std::string(target->per_joint ? "expected a number or an array of 3 numbers"
                                                     : "expected a number") +
                           " (" + unit + "), got " + Describe(value));
    }
  }
}

const LawEntry& CatalogEntryOrThrow(const std::string& name, const std::string& flag) {
  if (const LawEntry* entry = FindInCatalog(name)) return *entry;
  throw InputError(flag, "", UnknownControllerText(name));
}

const LawEntry& ClosedLoopEntryOrThrow(const std::string& name, const std::string& flag) {
  const LawEntry* entry = FindInCatalog(name);
  if (entry != nullptr && !entry->needs_schedule) return *entry;
  throw InputError(flag, "",
                   entry == nullptr
                       ? UnknownControllerText(name, ClosedLoopLawNames())
                       : "'" + name +
                             "' plays a voltage schedule, not a closed-loop law; expected "
                             "one of " +
                             JoinNames(ClosedLoopLawNames()));
}

ParameterList ResolveParameters(const LawEntry& entry, const Scenario& scenario,
                                const std::optional<std::filesystem::path>& params_file) {
  CheckScenarioOverrides(scenario);
  const std::string& name = entry.law.name;
  ParameterList parameters = entry.law.defaults();
  if (scenario.controllers.is_object()) {
    if (const auto it = scenario.controllers.find(name); it != scenario.controllers.end()) {
      ApplyOverrides(parameters, *it, scenario.file, "controllers." + name);
    }
  }
  if (params_file) {
    ApplyOverrides(parameters, ReadJsonFile(*params_file), params_file->string(), "");
  }
  return parameters;
}

void CheckScenarioOverrides(const Scenario& scenario) {
  if (!scenario.controllers.is_object()) return;  // ParseScenario refused it already
  for (const auto& [key, unused] : scenario.controllers.items()) {
    if (!key.empty() && key[0] == '$') continue;
    const LawEntry* entry = FindInCatalog(key);
    if (entry != nullptr && !entry->needs_schedule) continue;
    throw InputError(scenario.file, "controllers." + key,
                     entry == nullptr ? UnknownControllerText(key, ClosedLoopLawNames())
                                      : "unknown controller '" + key + "'; expected one of " +
                                            JoinNames(ClosedLoopLawNames()) + " (" + key +
                                            " has no parameters)");
  }
}

void CheckParamsInRun(const std::map<std::string, std::filesystem::path>& params,
                      std::span<const std::string> controllers, const std::string& run,
                      const std::string& how_to_add) {
  for (const auto& [name, file] : params) {
    const std::string field = "--params " + name + "=" + file.string();
    if (FindInCatalog(name) == nullptr) {
      throw InputError("command line", field, UnknownControllerText(name));
    }
    if (std::find(controllers.begin(), controllers.end(), name) == controllers.end()) {
      throw InputError("command line", field,
                       "'" + name + "' is not one of " + run + " (" + JoinNames(controllers) +
                           "); " + how_to_add);
    }
  }
}

}  // namespace eodbench
