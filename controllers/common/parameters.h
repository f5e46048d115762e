#ifndef EODBENCH_CONTROLLERS_COMMON_PARAMETERS_H_
#define EODBENCH_CONTROLLERS_COMMON_PARAMETERS_H_

#include <string>
#include <string_view>
#include <vector>

#include "controllers/common/types.h"

namespace eodbench {

// One named, documented, range-checked controller parameter. A parameter is a scalar
// (value.size() == 1) or one value per joint (value.size() == kJoints). This is the single
// description that the scenario reader, --params, the reports and the tuner all use; the
// controllers library itself stays free of JSON (bench/ maps it).
struct Parameter {
  std::string name;         // JSON key, snake_case
  std::string unit;         // e.g. "V/rad"
  std::string description;  // one line
  double min = 0.0;         // inclusive allowed range, checked by Validate()
  double max = 0.0;
  std::vector<double> value;
};

using ParameterList = std::vector<Parameter>;

// Throws std::invalid_argument naming `controller`, the parameter, the offending entry and
// the allowed range, e.g. "pid: kp[2] = -1 is outside [0, 10000] (V/rad)".
void Validate(std::string_view controller, const ParameterList& parameters);

// The parameter called `name`; throws std::invalid_argument if there is none.
const Parameter& Find(const ParameterList& parameters, std::string_view name);
Parameter& Find(ParameterList& parameters, std::string_view name);

// Convenience readers for controller constructors.
double Scalar(const ParameterList& parameters, std::string_view name);
Vec3 PerJoint(const ParameterList& parameters, std::string_view name);

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_COMMON_PARAMETERS_H_
