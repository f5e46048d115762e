#include "sliding_mode.h"

#include <algorithm>
#include <vector>

namespace my_controller {

const eodbench::ParameterTable<SlidingModeParameters>& SlidingModeController::Table() {
  using P = SlidingModeParameters;
  static const eodbench::ParameterTable<P> kTable(
      "smc", {{"lambda", "1/s", "sliding-surface slope, s = e' + lambda e", 0.0, 1e3, &P::lambda},
              {"k", "V", "switching gain", 0.0, 12.0, &P::k},
              {"phi", "rad/s", "boundary-layer width (sat(s/phi) replaces sign(s))", 1e-4, 10.0,
               &P::phi}});
  return kTable;
}

SlidingModeController::SlidingModeController(const SlidingModeParameters& parameters,
                                             const eodbench::ControllerContext& context)
    : parameters_(eodbench::Checked(Table(), parameters)),
      loop_(eodbench::CheckContext("smc", context)) {}

void SlidingModeController::Reset(const Measurement& measurement, const Reference& reference) {
  s_ = (reference.qdot - measurement.qdot) +
       parameters_.lambda.cwiseProduct(reference.q - measurement.q);
}

Vec3 SlidingModeController::Update(const Measurement& m, const Reference& r) noexcept {
  if (!eodbench::AllFinite(m, r)) return Vec3::Zero();
  const SlidingModeParameters& p = parameters_;
  const Vec3 e = r.q - m.q;
  const Vec3 e_rate = r.qdot - m.qdot;
  s_ = e_rate + p.lambda.cwiseProduct(e);
  const Vec3 mass = loop_.model->VoltageMassMatrix(m.q).diagonal();
  const Vec3 model_terms =
      loop_.model->VoltageCoriolisTimesRate(m.q, m.qdot) + loop_.model->VoltageGravity(m.q);
  Vec3 u;
  for (int i = 0; i < eodbench::kJoints; ++i) {
    const double sat = std::clamp(s_[i] / p.phi[i], -1.0, 1.0);
    u[i] = mass[i] * (r.qddot[i] + p.lambda[i] * e_rate[i]) + model_terms[i] + p.k[i] * sat;
  }
  return eodbench::SafeVolts(u, loop_.voltage_limit);
}

std::span<const eodbench::SignalInfo> SlidingModeController::Signals() const {
  static const std::vector<eodbench::SignalInfo> kSignals =
      eodbench::PerJointSignals({{"s", "rad/s", "sliding variable s = e' + lambda e"}});
  return kSignals;
}

void SlidingModeController::ReadSignals(std::span<double> out) const noexcept {
  for (int i = 0; i < eodbench::kJoints && i < static_cast<int>(out.size()); ++i) out[i] = s_[i];
}

}  // namespace my_controller
