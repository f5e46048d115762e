#include "controllers/common/parameters.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace eodbench {
namespace {

std::string Format(double x) {
  std::ostringstream out;
  out.precision(12);
  out << x;
  return out.str();
}

}  // namespace

void Validate(std::string_view controller, const ParameterList& parameters) {
  for (const Parameter& p : parameters) {
    if (p.value.size() != 1 && p.value.size() != static_cast<size_t>(kJoints)) {
      throw std::invalid_argument(std::string(controller) + ": " + p.name + " has " +
                                  std::to_string(p.value.size()) + " values, expected 1 or " +
                                  std::to_string(kJoints));
    }
    for (size_t i = 0; i < p.value.size(); ++i) {
      const double v = p.value[i];
      if (std::isfinite(v) && v >= p.min && v <= p.max) continue;
      std::string where = p.name;
      if (p.value.size() > 1) where += "[" + std::to_string(i) + "]";
      throw std::invalid_argument(std::string(controller) + ": " + where + " = " + Format(v) +
                                  " is outside [" + Format(p.min) + ", " + Format(p.max) + "]" +
                                  (p.unit.empty() ? "" : " (" + p.unit + ")"));
    }
  }
}

const Parameter& Find(const ParameterList& parameters, std::string_view name) {
  for (const Parameter& p : parameters) {
    if (p.name == name) return p;
  }
  throw std::invalid_argument("no parameter called '" + std::string(name) + "'");
}

Parameter& Find(ParameterList& parameters, std::string_view name) {
  const ParameterList& c = parameters;
  return const_cast<Parameter&>(Find(c, name));
}

double Scalar(const ParameterList& parameters, std::string_view name) {
  const Parameter& p = Find(parameters, name);
  if (p.value.size() != 1) {
    throw std::invalid_argument("parameter '" + p.name + "' is per joint, not a scalar");
  }
  return p.value[0];
}

Vec3 PerJoint(const ParameterList& parameters, std::string_view name) {
  const Parameter& p = Find(parameters, name);
  if (p.value.size() == 1) return Vec3::Constant(p.value[0]);
  if (p.value.size() != static_cast<size_t>(kJoints)) {
    throw std::invalid_argument("parameter '" + p.name + "' needs 1 or 3 values");
  }
  return Vec3(p.value[0], p.value[1], p.value[2]);
}

}  // namespace eodbench
