#include "controllers/computed_torque/computed_torque.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "controllers/common/guards.h"

namespace eodbench {
namespace {

constexpr const char* kName = "ctpd";

}  // namespace

const ParameterTable<ComputedTorqueParameters>& ComputedTorqueController::Table() {
  static const ParameterTable<ComputedTorqueParameters> kTable(
      kName, {{"kp", "1/s^2", "position gain", 0.0, 1e5, &ComputedTorqueParameters::kp},
              {"kd", "1/s", "rate gain", 0.0, 1e3, &ComputedTorqueParameters::kd}});
  return kTable;
}

ComputedTorqueController::ComputedTorqueController(const ComputedTorqueParameters& parameters,
                                                   const ControllerContext& context)
    : parameters_(Checked(Table(), parameters)), loop_(CheckContext(kName, context)) {}

void ComputedTorqueController::Reset(const Measurement& measurement, const Reference& reference) {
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
  const Vec3 w = loop_.model->VoltageMassMatrix(q) * accel +
                 loop_.model->VoltageCoriolisTimesRate(q, measurement.qdot) +
                 loop_.model->VoltageGravity(q);
  return SafeVolts(w, loop_.voltage_limit);
}

std::span<const SignalInfo> ComputedTorqueController::Signals() const {
  static const std::vector<SignalInfo> kSignals =
      PerJointSignals({{"error", "rad", "tracking error e = qd - q"},
                       {"rate_error", "rad/s", "rate error e' = qd' - q'"}});
  return kSignals;
}

void ComputedTorqueController::ReadSignals(std::span<double> out) const noexcept {
  const std::array<const Vec3*, 2> groups = {&state_.error, &state_.rate_error};
  size_t k = 0;
  for (const Vec3* g : groups) {
    for (int i = 0; i < kJoints && k < out.size(); ++i) out[k++] = (*g)[i];
  }
}

}  // namespace eodbench
