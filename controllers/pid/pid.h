#ifndef EODBENCH_CONTROLLERS_PID_PID_H_
#define EODBENCH_CONTROLLERS_PID_PID_H_

#include <span>
#include <string>

#include "controllers/common/controller.h"
#include "controllers/common/guards.h"
#include "controllers/common/parameters.h"

namespace eodbench {

// The paper's baseline: an independent PID per joint, acting on the angle error in radians
// and commanding volts. No model, no gravity compensation. At sample k, per joint i (Ts the
// control period, U_i the motor's voltage limit):
//
//   e_k   = qd_k - q_k                                          [rad]
//   v_k   = a v_(k-1) + (1 - a) qdot_k,   a = exp(-Ts / tau_d)  [rad/s]  filtered rate
//   I_k   = I_(k-1) + Ts Ki e_k + (Ts / T_t) (u_applied_k - w_(k-1))        [V]
//   w_k   = Kp e_k + I_k + Kd (qd'_k - v_k)                      [V]  unclamped command
//   u_k   = clamp(w_k, -U_i, U_i)                                [V]
//
// Kp [V/rad], Ki [V/(rad s)], Kd [V s/rad], tau_d [s] (0 = no extra filter), T_t [s].
//
// Choices (the paper gives no PID equations; see controllers/README.md):
// - Derivative: of the error, but with the reference rate qd' taken as given (exact, and 0
//   across a step) and only the measured rate low-passed. On steps this is derivative on
//   measurement (no kick); on smooth references it is derivative on error. The exact
//   pole mapping a = exp(-Ts/tau_d) keeps the filter stable for any tau_d >= 0.
// - Anti-windup: back-calculation with the voltage the plant actually applied, so it also
//   unwinds when something downstream clamps harder than this controller does. The
//   correction enters one sample late (u_applied_k is what w_(k-1) became). T_t >= Ts is
//   required (checked at construction) so one step never removes more than the excess.
// - Reset: I = 0, v = measured rate, w_(-1) = u_applied (no correction at the first sample).
//
// Update() is real-time safe. A non-finite input returns 0 V and leaves the state untouched
// (0 V is the safe command: the worm gear is self-locking); the output is clamped to +-U.
//
// Signals: error1..3 [rad], pid_integral1..3 [V], rate_filtered1..3 [rad/s],
// u_unclamped1..3 [V].
//
// The defaults are the frozen output of `eodbench tune --budget 150 --seed 1` on exp1
// (controllers/README.md, "Tuning"). kd sits on its tuning box's lower bound, so the tuned
// controller is in effect a PI controller.
struct PidParameters {
  Vec3 kp = Vec3::Constant(400.0);              // V/rad
  Vec3 ki = Vec3::Constant(3384.0);             // V/(rad s)
  Vec3 kd = Vec3::Constant(0.05);               // V s/rad
  Vec3 derivative_time = Vec3::Constant(0.01);  // s, tau_d (0 = no extra filter)
  Vec3 tracking_time = Vec3::Constant(0.05);    // s, T_t (>= Ts)
};

struct PidState {
  Vec3 error = Vec3::Zero();          // rad, e_k
  Vec3 integral = Vec3::Zero();       // V, I_k
  Vec3 rate_filtered = Vec3::Zero();  // rad/s, v_k
  Vec3 u_unclamped = Vec3::Zero();    // V, w_k
};

class PidController final : public Controller {
 public:
  using Parameters = PidParameters;
  // name, unit, range and member of every parameter, for the boundaries (JSON, reports, tuner).
  static const ParameterTable<PidParameters>& Table();

  // @throws std::invalid_argument (ParameterError for parameters) on a parameter outside its
  // range, T_t < Ts, or a context without a model or with a non-positive control period.
  PidController(const PidParameters& parameters, const ControllerContext& context);

  void Reset(const Measurement& measurement, const Reference& reference) override;
  Vec3 Update(const Measurement& measurement, const Reference& reference) noexcept override;
  std::span<const SignalInfo> Signals() const override;
  void ReadSignals(std::span<double> out) const noexcept override;

  const PidParameters& parameters() const { return parameters_; }
  const PidState& state() const { return state_; }

 private:
  PidParameters parameters_;
  CheckedContext loop_;              // Ts, U per joint
  Vec3 filter_pole_ = Vec3::Zero();  // a = exp(-Ts / tau_d)
  PidState state_;
};

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_PID_PID_H_
