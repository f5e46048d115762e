#ifndef EODBENCH_CONTROLLERS_RCSMC_RCSMC_H_
#define EODBENCH_CONTROLLERS_RCSMC_RCSMC_H_

#include <span>
#include <string>

#include "controllers/common/controller.h"
#include "controllers/common/guards.h"
#include "controllers/common/parameters.h"

namespace eodbench {

// The paper's comparison controller RCSMC, ref. [34] (B. Wang et al., IEEE Access 2020,
// doi 10.1109/ACCESS.2020.3034220): a continuous terminal sliding-mode law plus a linear
// extended state observer (ESO), one per joint. [34]'s own equations were not available;
// this is a reconstruction of that structure (controllers/README.md), not a transcription.
//
// Plant seen by joint i: q'' = f + b0 u, with f [rad/s^2] lumping everything else
// (coupling, gravity, back-EMF and viscous damping, friction, payload) and
//   b0_i(q) = 1 / M_T,ii(q)   [rad/(V s^2)], the nominal model at the measured q.
//
// ESO, state z = (z1 ~ q [rad], z2 ~ q' [rad/s], z3 ~ f [rad/s^2]). It is the exact
// zero-order-hold discretization of the triple integrator z1' = z2, z2' = z3 + b0 u,
// z3' = 0 at period T, in current-estimator form (the correction uses the sample just
// taken, so z3 is not one sample late):
//   predict  z1 <- z1 + T z2 + T^2/2 z3 + T^2/2 b0_(k-1) u_applied_k
//            z2 <- z2 + T z3 + T b0_(k-1) u_applied_k
//   correct  z  <- z + L (q_k - z1)
//   L = (1 - b^3,  3 (1 - b)^2 (1 + b) / (2 T),  (1 - b)^3 / T^2),   b = exp(-w_o T)
// which puts all three poles of the estimation error at b: the image of the continuous
// ESO's triple pole at -w_o. For w_o T -> 0, L / T -> (3 w_o, 3 w_o^2, w_o^3), the usual
// bandwidth parametrization. Stable for every w_o > 0, so 100 Hz sampling does not limit
// w_o the way forward Euler (which needs w_o T well below 1) would. The observer is fed the
// clamped voltage actually applied (u_applied), so it does not wind up in saturation, and
// b0_(k-1) is the gain the applied voltage was computed with.
//
// Control (e = qd - q [rad], e' = qd' - q' with the measured rate):
//   s = e' + c e                                                  [rad/s]
//   u = (1 / b0_k) [ qd'' + c e' - z3 + k1 s + k2 |s|^rho sign(s) ] [V], clamped to +-U
// With z3 = f this gives s' = -k1 s - k2 |s|^rho sign(s): the continuous (no sign(s)
// switching) terminal reaching law, s -> 0 in finite time for 0 < rho < 1, then e -> 0
// with rate c. c [1/s], k1 [1/s], k2 [rad^(1-rho) s^(rho-2)], rho [-], w_o [rad/s].
//
// Reset: z1 = q, z2 = q' (measured), z3 = -b0 u_applied (assumes the arm at rest, q'' = 0),
// so nothing jumps at t0. A non-finite input returns 0 V and leaves the state untouched.
//
// Signals: error1..3 [rad], s1..3 [rad/s], eso_position1..3 [rad], eso_rate1..3 [rad/s],
// eso_disturbance1..3 [rad/s^2] (z3, the lumped-disturbance estimate f).
//
// The defaults are the frozen output of `eodbench tune --budget 150 --seed 1` on exp1
// (controllers/README.md, "Tuning"); rho is not tuned.
struct RcsmcParameters {
  Vec3 c = Vec3::Constant(15.57);                   // 1/s, sliding-surface slope
  Vec3 k1 = Vec3::Constant(10.66);                  // 1/s, linear reaching gain
  Vec3 k2 = Vec3::Constant(0.7246);                 // rad^(1-rho) s^(rho-2), terminal gain
  Vec3 rho = Vec3::Constant(0.5);                   // -, 0 < rho < 1
  Vec3 observer_bandwidth = Vec3::Constant(44.63);  // rad/s, w_o
};

struct RcsmcState {
  Vec3 error = Vec3::Zero();  // rad
  Vec3 s = Vec3::Zero();      // rad/s
  Vec3 z1 = Vec3::Zero();     // rad
  Vec3 z2 = Vec3::Zero();     // rad/s
  Vec3 z3 = Vec3::Zero();     // rad/s^2
  Vec3 b0 = Vec3::Zero();     // rad/(V s^2), the gain used at the last sample
};

// Gains L = (l1, l2, l3) of the discrete current-form ESO above, for bandwidth w_o [rad/s]
// and period T [s].
Eigen::Vector3d DiscreteEsoGains(double bandwidth, double period);

class RcsmcController final : public Controller {
 public:
  using Parameters = RcsmcParameters;
  static const ParameterTable<RcsmcParameters>& Table();

  // @throws std::invalid_argument (ParameterError for parameters) on a parameter outside its
  // range, or a context without a model or with a non-positive control period.
  RcsmcController(const RcsmcParameters& parameters, const ControllerContext& context);

  void Reset(const Measurement& measurement, const Reference& reference) override;
  Vec3 Update(const Measurement& measurement, const Reference& reference) noexcept override;
  std::span<const SignalInfo> Signals() const override;
  void ReadSignals(std::span<double> out) const noexcept override;

  const RcsmcParameters& parameters() const { return parameters_; }
  const RcsmcState& state() const { return state_; }

 private:
  // b0 = 1 / M_T,ii(q) per joint.
  Vec3 InputGain(const Vec3& q) const noexcept;

  RcsmcParameters parameters_;
  CheckedContext loop_;  // nominal model, Ts, U per joint
  Eigen::Matrix<double, 3, kJoints> eso_gain_ = Eigen::Matrix<double, 3, kJoints>::Zero();
  // column i = L of joint i
  RcsmcState state_;
};

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_RCSMC_RCSMC_H_
