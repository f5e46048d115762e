#include "bench/tuning/box_overrides.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"

namespace eodbench {

TuningBox OverrideTuningBox(TuningBox box, const nlohmann::json& overrides, const std::string& file,
                            const ParameterList& parameters) {
  if (!overrides.is_object()) {
    throw InputError(file, "top level",
                     "expected {\"name\": {\"lower\": x, \"upper\": y, \"start\": z, \"log\": "
                     "true}, ...}, got " +
                         Describe(overrides));
  }
  for (const auto& item : overrides.items()) {
    // Not a structured binding: clang (the fuzz build) does not capture one in a lambda.
    const std::string& name = item.key();
    const nlohmann::json& fields = item.value();
    const Parameter* p = FindParameter(parameters, name);
    if (p == nullptr) {
      std::string names;
      for (const Parameter& q : parameters) names += (names.empty() ? "" : ", ") + q.name;
      throw InputError(file, name, "expected one of the law's parameters: " + names);
    }
    if (!fields.is_object()) {
      throw InputError(file, name,
                       "expected {\"lower\": x, \"upper\": y, \"start\": z, \"log\": true} "
                       "(each optional), got " +
                           Describe(fields));
    }
    auto it = std::find_if(box.begin(), box.end(),
                           [&](const TunedParameter& t) { return t.name == name; });
    const bool added = it == box.end();
    if (added) {
      for (const char* key : {"lower", "upper", "start"}) {
        if (!fields.contains(key)) {
          throw InputError(file, name + "." + key,
                           "is missing; '" + name +
                               "' is not in the tuning box, so lower, upper "
                               "and start are all needed");
        }
      }
      box.emplace_back(name, 0.0, 0.0, true, 0.0);
      it = box.end() - 1;
    }
    for (const auto& [key, value] : fields.items()) {
      const std::string field = name + "." + key;
      if (key == "log") {
        if (!value.is_boolean())
          throw InputError(file, field, "expected true or false, got " + Describe(value));
        it->log = value.get<bool>();
      } else if (key == "lower" || key == "upper" || key == "start") {
        const double x = CheckedNumber(value, file, field, p->min, p->max, p->unit);
        (key == "lower" ? it->lower : key == "upper" ? it->upper : it->start) = x;
      } else {
        throw InputError(file, field, "unknown key; expected lower, upper, start or log");
      }
    }
  }
  Translate<std::invalid_argument>({file, "tuning box", ""},
                                   [&] { ValidateTuningBox(box, parameters); });
  return box;
}

}  // namespace eodbench
