#include "controllers/common/parameters.h"

#include <cmath>

#include "controllers/common/number_text.h"

namespace eodbench {
namespace {

std::string Law(std::string_view law) { return std::string(law) + ": "; }

}  // namespace

const Parameter* FindParameter(const ParameterList& list, std::string_view name) {
  for (const Parameter& p : list) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

Parameter* FindParameter(ParameterList& list, std::string_view name) {
  for (Parameter& p : list) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

namespace parameters_internal {

void CheckRange(std::string_view law, std::string_view name, int index, double value, double min,
                double max, std::string_view unit) {
  if (std::isfinite(value) && value >= min && value <= max) return;
  std::string where(name);
  if (index >= 0) where += "[" + std::to_string(index) + "]";
  throw ParameterError(Law(law) + where + " = " + NumberText(value) + " is outside [" +
                       NumberText(min) + ", " + NumberText(max) + "]" +
                       (unit.empty() ? "" : " (" + std::string(unit) + ")"));
}

void FailShape(std::string_view law, std::string_view name, size_t size, bool per_joint) {
  throw ParameterError(Law(law) + std::string(name) + " has " + std::to_string(size) +
                       " values, expected " + (per_joint ? "1 or 3" : "1"));
}

void FailUnknown(std::string_view law, std::string_view name) {
  throw ParameterError(Law(law) + "no parameter called '" + std::string(name) + "'");
}

void FailMissing(std::string_view law, std::string_view name) {
  throw ParameterError(Law(law) + "parameter '" + std::string(name) + "' is missing");
}

}  // namespace parameters_internal
}  // namespace eodbench
