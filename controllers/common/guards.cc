#include "controllers/common/guards.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace eodbench {

bool AllFinite(const Measurement& m, const Reference& r) noexcept {
  return m.q.allFinite() && m.qdot.allFinite() && m.u_applied.allFinite() && r.q.allFinite() &&
         r.qdot.allFinite() && r.qddot.allFinite();
}

void ValidateContext(std::string_view controller, const NominalModel* model,
                     double control_period) {
  if (model == nullptr) {
    throw std::invalid_argument(std::string(controller) + ": the context has no nominal model");
  }
  if (!(std::isfinite(control_period) && control_period > 0.0)) {
    throw std::invalid_argument(std::string(controller) + ": control_period = " +
                                std::to_string(control_period) + " s must be > 0");
  }
}

Vec3 VoltageLimits(const NominalModel& model) noexcept {
  Vec3 limit;
  for (int i = 0; i < kJoints; ++i) limit[i] = model.parameters().motors[i].voltage_limit;
  return limit;
}

Vec3 SafeVolts(const Vec3& command, const Vec3& limit) noexcept {
  Vec3 u;
  for (int i = 0; i < kJoints; ++i) {
    u[i] = std::isnan(command[i]) ? 0.0 : std::clamp(command[i], -limit[i], limit[i]);
  }
  return u;
}

}  // namespace eodbench
