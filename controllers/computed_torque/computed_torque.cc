#include "controllers/computed_torque/computed_torque.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "controllers/common/guards.h"

namespace eodbench {
namespace {

constexpr const char* kName = "ctpd";


}  // namespace

ParameterList ComputedTorqueDefaults() {
  // Frozen output of `eodbench tune --budget 150 --seed 1` on exp1 (controllers/README.md),
  // from the critically damped start Kp = 20^2, Kd = 2 * 20. Without an integral the worm
  // gear's drag (~0.6 V) leaves about 0.6 / (M_T Kp) ~ 0.02 deg of error at these gains.
  return {
      {"kp", "1/s^2", "position gain", 0.0, 1e5, {2573.0}},
      {"kd", "1/s", "rate gain", 0.0, 1e3, {32.0}},
  };
}

ComputedTorqueController::ComputedTorqueController(const ParameterList& parameters,
                                                   const ControllerContext& context)
    : model_(context.model) {
  Validate(kName, parameters);
  ValidateContext(kName, context.model, context.control_period);
  parameters_ = ComputedTorqueParameters{PerJoint(parameters, "kp"), PerJoint(parameters, "kd")};
  voltage_limit_ = VoltageLimits(*model_);
}

void ComputedTorqueController::Reset(const Measurement& measurement,
                                     const Reference& reference) {
  state_.error = reference.q - measurement.q;
  state_.rate_error = reference.qdot - measurement.qdot;
}

Vec3 ComputedTorqueController::Update(const Measurement& measurement,
                                      const Reference& reference) noexcept {
  if (!AllFinite(measurement, reference)) return Vec3::Zero();
  const Vec3& q = measurement.q;
  state_.error = reference.q - q;
  state_.rate_error = reference.qdot - measurement.qdot;
  const Vec3 accel = reference.qddot + parameters_.kd.cwiseProduct(state_.rate_error) +
                     parameters_.kp.cwiseProduct(state_.error);
  const Vec3 w = model_->VoltageMassMatrix(q) * accel +
                 model_->VoltageCoriolisTimesRate(q, measurement.qdot) +
                 model_->VoltageGravity(q);
  return SafeVolts(w, voltage_limit_);
}

std::span<const std::string> ComputedTorqueController::SignalNames() const {
  static const std::array<std::string, 6> kNames = {"error1",      "error2",      "error3",
                                                    "rate_error1", "rate_error2", "rate_error3"};
  return kNames;
}

void ComputedTorqueController::ReadSignals(std::span<double> out) const noexcept {
  const std::array<const Vec3*, 2> groups = {&state_.error, &state_.rate_error};
  size_t k = 0;
  for (const Vec3* g : groups) {
    for (int i = 0; i < kJoints && k < out.size(); ++i) out[k++] = (*g)[i];
  }
}

}  // namespace eodbench
