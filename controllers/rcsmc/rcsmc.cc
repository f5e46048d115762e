#include "controllers/rcsmc/rcsmc.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "controllers/common/guards.h"

namespace eodbench {
namespace {

constexpr const char* kName = "rcsmc";

// sign(x) |x|^p, 0 at 0.
double SignedPower(double x, double p) {
  if (x == 0.0) return 0.0;
  return std::copysign(std::pow(std::abs(x), p), x);
}

}  // namespace

Eigen::Vector3d DiscreteEsoGains(double bandwidth, double period) {
  const double b = std::exp(-bandwidth * period);
  const double d = 1.0 - b;
  return Eigen::Vector3d(1.0 - b * b * b, 1.5 * d * d * (1.0 + b) / period,
                         d * d * d / (period * period));
}

const ParameterTable<RcsmcParameters>& RcsmcController::Table() {
  static const ParameterTable<RcsmcParameters> kTable(
      kName, {{"c", "1/s", "sliding-surface slope, s = e' + c e", 0.0, 1e3, &RcsmcParameters::c},
              {"k1", "1/s", "linear reaching gain", 0.0, 1e3, &RcsmcParameters::k1},
              {"k2", "rad^(1-rho) s^(rho-2)", "terminal (fractional-power) reaching gain", 0.0, 1e3,
               &RcsmcParameters::k2},
              {"rho", "-", "exponent of the terminal term, 0 < rho < 1", 0.05, 0.95,
               &RcsmcParameters::rho},
              {"observer_bandwidth", "rad/s", "ESO bandwidth w_o (triple pole)", 0.1, 1e3,
               &RcsmcParameters::observer_bandwidth}});
  return kTable;
}

RcsmcController::RcsmcController(const RcsmcParameters& parameters,
                                 const ControllerContext& context)
    : parameters_(Checked(Table(), parameters)), loop_(CheckContext(kName, context)) {
  for (int i = 0; i < kJoints; ++i) {
    eso_gain_.col(i) = DiscreteEsoGains(parameters_.observer_bandwidth[i], loop_.period);
  }
}

Vec3 RcsmcController::InputGain(const Vec3& q) const noexcept {
  return loop_.model->VoltageMassMatrix(q).diagonal().cwiseInverse();
}

void RcsmcController::Reset(const Measurement& measurement, const Reference& reference) {
  state_ = RcsmcState{};
  state_.error = reference.q - measurement.q;
  state_.s = reference.qdot - measurement.qdot + parameters_.c.cwiseProduct(state_.error);
  state_.b0 = InputGain(measurement.q);
  state_.z1 = measurement.q;
  state_.z2 = measurement.qdot;
  state_.z3 = -state_.b0.cwiseProduct(measurement.u_applied);
}

Vec3 RcsmcController::Update(const Measurement& measurement, const Reference& reference) noexcept {
  if (!AllFinite(measurement, reference)) return Vec3::Zero();
  const RcsmcParameters& p = parameters_;
  RcsmcState& x = state_;
  const double t = loop_.period;
  const Vec3 b0 = InputGain(measurement.q);
  Vec3 w;
  for (int i = 0; i < kJoints; ++i) {
    // ESO: predict with the voltage held since the last sample, then correct with q_k.
    const double bu = x.b0[i] * measurement.u_applied[i];
    const double z1 = x.z1[i] + t * x.z2[i] + 0.5 * t * t * (x.z3[i] + bu);
    const double z2 = x.z2[i] + t * (x.z3[i] + bu);
    const double z3 = x.z3[i];
    const double innovation = measurement.q[i] - z1;
    x.z1[i] = z1 + eso_gain_(0, i) * innovation;
    x.z2[i] = z2 + eso_gain_(1, i) * innovation;
    x.z3[i] = z3 + eso_gain_(2, i) * innovation;

    x.error[i] = reference.q[i] - measurement.q[i];
    const double rate_error = reference.qdot[i] - measurement.qdot[i];
    x.s[i] = rate_error + p.c[i] * x.error[i];
    const double accel = reference.qddot[i] + p.c[i] * rate_error - x.z3[i] + p.k1[i] * x.s[i] +
                         p.k2[i] * SignedPower(x.s[i], p.rho[i]);
    w[i] = accel / b0[i];
  }
  x.b0 = b0;
  return SafeVolts(w, loop_.voltage_limit);
}

std::span<const SignalInfo> RcsmcController::Signals() const {
  // In the order of ReadSignals' groups.
  static const std::vector<SignalInfo> kSignals = PerJointSignals({
      {"error", "rad", "tracking error e = qd - q"},
      {"s", "rad/s", "sliding surface s = e' + c e"},
      {"eso_position", "rad", "observer state z1, the estimate of q"},
      {"eso_rate", "rad/s", "observer state z2, the estimate of q'"},
      {"eso_disturbance", "rad/s^2", "observer state z3, the estimate of the lumped disturbance f"},
  });
  return kSignals;
}

void RcsmcController::ReadSignals(std::span<double> out) const noexcept {
  const std::array<const Vec3*, 5> groups = {&state_.error, &state_.s, &state_.z1, &state_.z2,
                                             &state_.z3};
  size_t k = 0;
  for (const Vec3* g : groups) {
    for (int i = 0; i < kJoints && k < out.size(); ++i) out[k++] = (*g)[i];
  }
}

}  // namespace eodbench
