#ifndef EODBENCH_CONTROLLERS_COMPUTED_TORQUE_COMPUTED_TORQUE_H_
#define EODBENCH_CONTROLLERS_COMPUTED_TORQUE_COMPUTED_TORQUE_H_

#include <span>
#include <string>

#include "controllers/common/controller.h"
#include "controllers/common/guards.h"
#include "controllers/common/parameters.h"

namespace eodbench {

// The worked example of controllers/README.md ("How to add a controller"), registered as
// "ctpd"; not one of the paper's controllers. Computed-torque PD on the voltage-level model
// (11) with D_T = 0:
//
//   e = qd - q [rad],  e' = qd' - q' [rad/s]
//   u = M_T(q) (qd'' + Kd e' + Kp e) + C_T(q, q') q' + G_T(q)   [V], clamped to +-U
//
// On the nominal model the error obeys e'' + Kd e' + Kp e = 0. Kp [1/s^2], Kd [1/s].
// It has no state beyond the last error (for the signals). A non-finite input returns 0 V.
//
// Signals: error1..3 [rad], rate_error1..3 [rad/s].
//
// The defaults are the frozen output of `eodbench tune --budget 150 --seed 1` on exp1
// (controllers/README.md), from the critically damped start Kp = 20^2, Kd = 2 * 20. Without an
// integral the worm gear's drag (~0.6 V) leaves about 0.6 / (M_T Kp) ~ 0.02 deg of error.
struct ComputedTorqueParameters {
  Vec3 kp = Vec3::Constant(2573.0);  // 1/s^2
  Vec3 kd = Vec3::Constant(32.0);    // 1/s
};

struct ComputedTorqueState {
  Vec3 error = Vec3::Zero();       // rad
  Vec3 rate_error = Vec3::Zero();  // rad/s
};

class ComputedTorqueController final : public Controller {
 public:
  using Parameters = ComputedTorqueParameters;
  static const ParameterTable<ComputedTorqueParameters>& Table();

  // @throws std::invalid_argument (ParameterError for parameters) on a parameter outside its
  // range or a context without a model.
  ComputedTorqueController(const ComputedTorqueParameters& parameters,
                           const ControllerContext& context);

  void Reset(const Measurement& measurement, const Reference& reference) override;
  Vec3 Update(const Measurement& measurement, const Reference& reference) noexcept override;
  std::span<const SignalInfo> Signals() const override;
  void ReadSignals(std::span<double> out) const noexcept override;

 private:
  ComputedTorqueParameters parameters_;
  CheckedContext loop_;  // nominal model, U per joint
  ComputedTorqueState state_;
};

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_COMPUTED_TORQUE_COMPUTED_TORQUE_H_
