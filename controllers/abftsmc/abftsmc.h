#ifndef EODBENCH_CONTROLLERS_ABFTSMC_ABFTSMC_H_
#define EODBENCH_CONTROLLERS_ABFTSMC_ABFTSMC_H_

#include <span>
#include <string>

#include "controllers/common/controller.h"
#include "controllers/common/guards.h"
#include "controllers/common/parameters.h"

namespace eodbench {

// The paper's controller: adaptive backstepping fast-terminal sliding-mode control,
// eqs. (14)-(32), on the voltage-level model (11) M_T q'' + C_T q' + G_T + D_T = u.
// Vectors are per joint, products of vectors are elementwise, lambda, delta and the four
// adaptive gains are diagonal (one value per joint).
//
// Errors and surface, (14), (17), (20):
//   e1 = qd - q                                           [rad]
//   e2 = qd' + lambda e1 - q'                             [rad/s]
//   s  = e2 + a e1 + b |e1|^delta sign(e1)                [rad/s]
// Control, (28) with D_T = 0 and tanh(s/phi) for sign(s):
//   r  = qd'' + (lambda + a) e1' + b delta |e1|^(delta-1) e1' + h s + K tanh(s/phi)  [rad/s^2]
//   u  = M_T(q) r + C_T(q, q') q' + G_T(q)                [V], clamped to +-U
// (M_T times the bracket of (28) distributes over M_T^-1 C_T and M_T^-1 G_T, so neither
// M_T^-1 nor a solve is needed; M_T is the full matrix.)
// Adaptive laws (32), integrated by forward Euler at the control period T: the gains used
// at sample k are those integrated up to sample k-1, then, with m = M_T,ii(q) and
// g = h + (K/phi) sech^2(s/phi) (= du/ds / m):
//   K <- K + T w e1 Theta m tanh(s/phi)
//   h <- h + T w e1 Theta m s
//   a <- a + T w e1^2 Theta m g
//   b <- b + T w e1 Theta m g |e1|^delta sign(e1)
// each then projected onto [f_lo, f_hi] x its initial value. (a, b, h, K are the paper's
// alpha-hat, beta-hat, eta-hat, K-hat; initial values alpha0, beta0, eta0, K0.)
//
// Interpretations of the paper (controllers/README.md has the reasoning):
// - D_T = 0: the disturbance is unknown to the controller.
// - tanh(s/phi) replaces sign(s) in (28); phi = 1 rad/s is the paper's tanh(s) of (31).
//   The adaptive laws use the same phi: d tanh(s/phi)/ds = sech^2(s/phi)/phi, which is
//   (31)'s 4e^-2s/(1+e^-2s)^2 at phi = 1. sech^2 is computed from e^-2|x| (never overflows).
// - M_a(q) = diag(M_T(q)): joint i's law uses m = M_T,ii(q) at the measured q.
// - Theta_i = sign(dq_i / du_i) with dq = q_k - q_(k-1) and du = u_applied_k -
//   u_applied_(k-1) (the clamped voltages actually applied). Theta = +1 at reset and is
//   kept from the last sample whenever dq_i or du_i is exactly 0 (no sign information), so
//   it is always +-1.
// - "sign^delta(e1)" in the beta law is read as |e1|^delta sign(e1) = ds/db, which is what
//   the chain rule of (31) gives; the alpha law keeps e1^2 as printed (= e1 ds/da).
// - Projection bounds f_lo = 0.1, f_hi = 10 (parameters) keep every gain positive and finite.
// - Table 3's values (lambda = 40, delta = 1.2, K0 = 12, eta0 = 0.5, alpha0 = 5, beta0 = 1.5)
//   are used as published in SI/radian units; the paper states no units for them.
// - The learning rate w is not given in the paper; its default (20.73) is what
//   `eodbench tune` found on exp1 (Table 3's gains stay as published).
//
// Numerics: with delta > 1 the surface is not finite-time near the origin: there
// |e1|^delta is dominated by the linear term a e1, and e1 decays exponentially (rate about
// lambda + a), not in finite time. For 1 < delta < 2, |e1|^(delta-1) is continuous and
// bounded (0 at e1 = 0) but not Lipschitz at 0 (unbounded derivative); the law never
// differentiates it and only multiplies e1' by it, so u stays bounded and delta = 1.2 is
// harmless. For delta < 1 the term itself would be unbounded at e1 = 0, so delta < 1 is
// rejected (allowed range [1, 2]).
//
// Units (SI, rad): lambda, a, h [1/s]; b [rad^(1-delta)/s]; K [rad/s^2]; phi [rad/s];
// w: no single consistent unit exists (each of the four laws would need another one), so
// it is a plain number applied to the SI values above.
//
// Reset: gains = initial values, Theta = +1, previous q and u_applied from the measurement.
// A non-finite input returns 0 V and leaves the state untouched.
//
// Signals (the table of Signals()): error1..3 [rad], s1..3 [rad/s], alpha_hat1..3 [1/s],
// beta_hat1..3 [rad^(1-delta)/s], eta_hat1..3 [1/s], k_hat1..3 [rad/s^2], theta1..3 [1].
//
// The defaults: Table 3 as published, and the interpretation parameters. The paper gives no
// learning rate; 20.73 is the frozen output of `eodbench tune --budget 150 --seed 1` on exp1
// (controllers/README.md, "Tuning").
struct AbftsmcParameters {
  Vec3 lambda = Vec3::Constant(40.0);  // 1/s, Table 3
  Vec3 delta = Vec3::Constant(1.2);    // -, 1 <= delta <= 2, Table 3
  Vec3 k0 = Vec3::Constant(12.0);      // rad/s^2, Table 3
  Vec3 eta0 = Vec3::Constant(0.5);     // 1/s, Table 3
  Vec3 alpha0 = Vec3::Constant(5.0);   // 1/s, Table 3
  Vec3 beta0 = Vec3::Constant(1.5);    // rad^(1-delta)/s, Table 3
  double learning_rate = 20.73;        // w (not in the paper; tuned)
  double tanh_width = 1.0;             // rad/s, phi
  double gain_min_factor = 0.1;        // f_lo
  double gain_max_factor = 10.0;       // f_hi
};

struct AbftsmcState {
  Vec3 error = Vec3::Zero();       // rad, e1
  Vec3 s = Vec3::Zero();           // rad/s
  Vec3 alpha_hat = Vec3::Zero();   // 1/s
  Vec3 beta_hat = Vec3::Zero();    // rad^(1-delta)/s
  Vec3 eta_hat = Vec3::Zero();     // 1/s
  Vec3 k_hat = Vec3::Zero();       // rad/s^2
  Vec3 theta = Vec3::Ones();       // -, +-1
  Vec3 q_previous = Vec3::Zero();  // rad
  Vec3 u_previous = Vec3::Zero();  // V, u_applied at the previous sample
};

// sech^2(x) = 4 e^-2|x| / (1 + e^-2|x|)^2, finite for every finite x.
double SechSquared(double x) noexcept;

class AbftsmcController final : public Controller {
 public:
  using Parameters = AbftsmcParameters;
  static const ParameterTable<AbftsmcParameters>& Table();

  // @throws std::invalid_argument (ParameterError for parameters) on a parameter outside its
  // range (the ranges make gain_min_factor <= 1 <= gain_max_factor), or a context without a
  // model or with a non-positive control period.
  AbftsmcController(const AbftsmcParameters& parameters, const ControllerContext& context);

  void Reset(const Measurement& measurement, const Reference& reference) override;
  Vec3 Update(const Measurement& measurement, const Reference& reference) noexcept override;
  std::span<const SignalInfo> Signals() const override;
  void ReadSignals(std::span<double> out) const noexcept override;

  const AbftsmcParameters& parameters() const { return parameters_; }
  const AbftsmcState& state() const { return state_; }

 private:
  AbftsmcParameters parameters_;
  CheckedContext loop_;  // nominal model, Ts, U per joint
  AbftsmcState state_;
};

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_ABFTSMC_ABFTSMC_H_
