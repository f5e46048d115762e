#ifndef EODBENCH_CONTROLLERS_COMMON_GUARDS_H_
#define EODBENCH_CONTROLLERS_COMMON_GUARDS_H_

#include <string_view>

#include "controllers/common/nominal_model.h"
#include "controllers/common/types.h"

namespace eodbench {

// The checks every control law makes, in one place.

// true if every number the controller is given is finite. A controller whose inputs are not
// returns 0 V and keeps its state: with self-locking worm gears 0 V holds the arm.
bool AllFinite(const Measurement& measurement, const Reference& reference) noexcept;

// Throws std::invalid_argument naming `controller` unless there is a nominal model and the
// control period is a finite positive number of seconds.
void ValidateContext(std::string_view controller, const NominalModel* model, double control_period);

// The supply limit of each joint's motor, V.
Vec3 VoltageLimits(const NominalModel& model) noexcept;

// The command actually sent: NaN -> 0 V, otherwise clamped to [-limit, limit] (so +-inf goes
// to +-limit).
Vec3 SafeVolts(const Vec3& command, const Vec3& limit) noexcept;

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_COMMON_GUARDS_H_
