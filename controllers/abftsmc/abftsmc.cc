#include "controllers/abftsmc/abftsmc.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "controllers/common/guards.h"

namespace eodbench {
namespace {

constexpr const char* kName = "abftsmc";

double Sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace

double SechSquared(double x) noexcept {
  const double e = std::exp(-2.0 * std::abs(x));  // in (0, 1]
  const double d = 1.0 + e;
  return 4.0 * e / (d * d);
}

const ParameterTable<AbftsmcParameters>& AbftsmcController::Table() {
  using P = AbftsmcParameters;
  static const ParameterTable<P> kTable(
      kName,
      {{"lambda", "1/s", "virtual-control gain lambda of (16), Table 3", 0.0, 1e3, &P::lambda},
       {"delta", "-", "exponent of the terminal term of (20), Table 3", 1.0, 2.0, &P::delta},
       {"k0", "rad/s^2", "initial reaching gain K0, Table 3", 0.0, 1e4, &P::k0},
       {"eta0", "1/s", "initial proportional reaching gain eta0, Table 3", 0.0, 1e3, &P::eta0},
       {"alpha0", "1/s", "initial surface gain alpha0, Table 3", 0.0, 1e3, &P::alpha0},
       {"beta0", "rad^(1-delta)/s", "initial terminal surface gain beta0, Table 3", 0.0, 1e3,
        &P::beta0},
       {"learning_rate", "-", "learning rate w of the adaptive laws (32)", 0.0, 1e6,
        &P::learning_rate},
       {"tanh_width", "rad/s", "boundary width phi of tanh(s/phi) replacing sign(s)", 1e-4, 1e3,
        &P::tanh_width},
       {"gain_min_factor", "-", "projection: each gain >= this x its initial value", 0.0, 1.0,
        &P::gain_min_factor},
       {"gain_max_factor", "-", "projection: each gain <= this x its initial value", 1.0, 1e3,
        &P::gain_max_factor}});
  return kTable;
}

AbftsmcController::AbftsmcController(const AbftsmcParameters& parameters,
                                     const ControllerContext& context)
    : parameters_(Checked(Table(), parameters)), loop_(CheckContext(kName, context)) {}

void AbftsmcController::Reset(const Measurement& measurement, const Reference& reference) {
  const AbftsmcParameters& p = parameters_;
  state_ = AbftsmcState{};
  state_.alpha_hat = p.alpha0;
  state_.beta_hat = p.beta0;
  state_.eta_hat = p.eta0;
  state_.k_hat = p.k0;
  state_.theta = Vec3::Ones();
  state_.q_previous = measurement.q;
  state_.u_previous = measurement.u_applied;
  state_.error = reference.q - measurement.q;
  for (int i = 0; i < kJoints; ++i) {
    const double e1 = state_.error[i];
    state_.s[i] = reference.qdot[i] + p.lambda[i] * e1 - measurement.qdot[i] + p.alpha0[i] * e1 +
                  p.beta0[i] * std::pow(std::abs(e1), p.delta[i]) * Sign(e1);
  }
}

Vec3 AbftsmcController::Update(const Measurement& measurement,
                               const Reference& reference) noexcept {
  if (!AllFinite(measurement, reference)) return Vec3::Zero();
  const AbftsmcParameters& p = parameters_;
  AbftsmcState& x = state_;
  const Vec3& q = measurement.q;
  const Mat3 mass = loop_.model->VoltageMassMatrix(q);

  // Surface and the bracket r of (28) with the gains integrated up to the last sample.
  Vec3 r;
  Vec3 power;  // |e1|^delta sign(e1) = ds/db
  Vec3 e1;
  for (int i = 0; i < kJoints; ++i) {
    e1[i] = reference.q[i] - q[i];
    const double e1_rate = reference.qdot[i] - measurement.qdot[i];
    const double abs_e1 = std::abs(e1[i]);
    power[i] = std::pow(abs_e1, p.delta[i]) * Sign(e1[i]);
    const double e2 = reference.qdot[i] + p.lambda[i] * e1[i] - measurement.qdot[i];
    x.s[i] = e2 + x.alpha_hat[i] * e1[i] + x.beta_hat[i] * power[i];
    r[i] = reference.qddot[i] + (p.lambda[i] + x.alpha_hat[i]) * e1_rate +
           x.beta_hat[i] * p.delta[i] * std::pow(abs_e1, p.delta[i] - 1.0) * e1_rate +
           x.eta_hat[i] * x.s[i] + x.k_hat[i] * std::tanh(x.s[i] / p.tanh_width);
  }
  x.error = e1;
  const Vec3 w = mass * r + loop_.model->VoltageCoriolisTimesRate(q, measurement.qdot) +
                 loop_.model->VoltageGravity(q);

  // Theta = sign(dq/du), kept when either difference carries no sign.
  for (int i = 0; i < kJoints; ++i) {
    const double dq = q[i] - x.q_previous[i];
    const double du = measurement.u_applied[i] - x.u_previous[i];
    if (dq != 0.0 && du != 0.0) x.theta[i] = Sign(dq) * Sign(du);
  }
  x.q_previous = q;
  x.u_previous = measurement.u_applied;

  // Adaptive laws (32), forward Euler, then projection onto the bounds.
  const double phi = p.tanh_width;
  for (int i = 0; i < kJoints; ++i) {
    const double common = loop_.period * p.learning_rate * e1[i] * x.theta[i] * mass(i, i);
    const double du_ds = x.eta_hat[i] + (x.k_hat[i] / phi) * SechSquared(x.s[i] / phi);
    const double k_next = x.k_hat[i] + common * std::tanh(x.s[i] / phi);
    const double eta_next = x.eta_hat[i] + common * x.s[i];
    const double alpha_next = x.alpha_hat[i] + common * e1[i] * du_ds;
    const double beta_next = x.beta_hat[i] + common * du_ds * power[i];
    x.k_hat[i] = std::clamp(k_next, p.gain_min_factor * p.k0[i], p.gain_max_factor * p.k0[i]);
    x.eta_hat[i] =
        std::clamp(eta_next, p.gain_min_factor * p.eta0[i], p.gain_max_factor * p.eta0[i]);
    x.alpha_hat[i] =
        std::clamp(alpha_next, p.gain_min_factor * p.alpha0[i], p.gain_max_factor * p.alpha0[i]);
    x.beta_hat[i] =
        std::clamp(beta_next, p.gain_min_factor * p.beta0[i], p.gain_max_factor * p.beta0[i]);
  }

  return SafeVolts(w, loop_.voltage_limit);
}

std::span<const SignalInfo> AbftsmcController::Signals() const {
  // In the order of ReadSignals' groups.
  static const std::vector<SignalInfo> kSignals = PerJointSignals({
      {"error", "rad", "tracking error e1 = qd - q, (14)"},
      {"s", "rad/s", "sliding surface s of (20)"},
      {"alpha_hat", "1/s", "adaptive surface gain alpha-hat, (32)"},
      {"beta_hat", "rad^(1-delta)/s", "adaptive terminal surface gain beta-hat, (32)"},
      {"eta_hat", "1/s", "adaptive proportional reaching gain eta-hat, (32)"},
      {"k_hat", "rad/s^2", "adaptive reaching gain K-hat, (32)"},
      {"theta", "1", "Theta = sign(dq/du), +-1: the sign of the joint's response to voltage"},
  });
  return kSignals;
}

void AbftsmcController::ReadSignals(std::span<double> out) const noexcept {
  const std::array<const Vec3*, 7> groups = {&state_.error,    &state_.s,       &state_.alpha_hat,
                                             &state_.beta_hat, &state_.eta_hat, &state_.k_hat,
                                             &state_.theta};
  size_t k = 0;
  for (const Vec3* g : groups) {
    for (int i = 0; i < kJoints && k < out.size(); ++i) out[k++] = (*g)[i];
  }
}

}  // namespace eodbench
