#include "controllers/pid/pid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "controllers/common/guards.h"
#include "controllers/common/number_text.h"

namespace eodbench {
namespace {

constexpr const char* kName = "pid";

}  // namespace

const ParameterTable<PidParameters>& PidController::Table() {
  static const ParameterTable<PidParameters> kTable(
      kName,
      {{"kp", "V/rad", "proportional gain", 0.0, 1e4, &PidParameters::kp},
       {"ki", "V/(rad s)", "integral gain", 0.0, 1e5, &PidParameters::ki},
       {"kd", "V s/rad", "derivative gain", 0.0, 1e3, &PidParameters::kd},
       {"derivative_time", "s", "time constant of the low-pass on the measured rate, 0 = none", 0.0,
        1.0, &PidParameters::derivative_time},
       {"tracking_time", "s", "anti-windup back-calculation time constant T_t (>= Ts)", 1e-3, 100.0,
        &PidParameters::tracking_time}});
  return kTable;
}

PidController::PidController(const PidParameters& parameters, const ControllerContext& context)
    : parameters_(Checked(Table(), parameters)), loop_(CheckContext(kName, context)) {
  for (int i = 0; i < kJoints; ++i) {
    if (parameters_.tracking_time[i] < loop_.period) {
      throw ParameterError(std::string(kName) + ": tracking_time[" + std::to_string(i) +
                           "] = " + NumberText(parameters_.tracking_time[i]) +
                           " s is below the control period " + NumberText(loop_.period) + " s");
    }
    const double tau = parameters_.derivative_time[i];
    filter_pole_[i] = tau > 0.0 ? std::exp(-loop_.period / tau) : 0.0;
  }
}

void PidController::Reset(const Measurement& measurement, const Reference& reference) {
  state_ = PidState{};
  state_.error = reference.q - measurement.q;
  state_.rate_filtered = measurement.qdot;
  state_.u_unclamped = measurement.u_applied;
}

Vec3 PidController::Update(const Measurement& measurement, const Reference& reference) noexcept {
  if (!AllFinite(measurement, reference)) return Vec3::Zero();
  const PidParameters& p = parameters_;
  PidState& x = state_;
  for (int i = 0; i < kJoints; ++i) {
    const double a = filter_pole_[i];
    x.error[i] = reference.q[i] - measurement.q[i];
    x.rate_filtered[i] = a * x.rate_filtered[i] + (1.0 - a) * measurement.qdot[i];
    const double excess = measurement.u_applied[i] - x.u_unclamped[i];
    x.integral[i] +=
        loop_.period * p.ki[i] * x.error[i] + (loop_.period / p.tracking_time[i]) * excess;
    x.u_unclamped[i] =
        p.kp[i] * x.error[i] + x.integral[i] + p.kd[i] * (reference.qdot[i] - x.rate_filtered[i]);
  }
  return SafeVolts(x.u_unclamped, loop_.voltage_limit);
}

std::span<const SignalInfo> PidController::Signals() const {
  // In the order of ReadSignals' groups.
  static const std::vector<SignalInfo> kSignals = PerJointSignals({
      {"error", "rad", "tracking error e = qd - q"},
      {"pid_integral", "V", "integral term I, with the back-calculation anti-windup"},
      {"rate_filtered", "rad/s", "low-passed measured rate v"},
      {"u_unclamped", "V", "command w before the clamp to the voltage limit"},
  });
  return kSignals;
}

void PidController::ReadSignals(std::span<double> out) const noexcept {
  const std::array<const Vec3*, 4> groups = {&state_.error, &state_.integral, &state_.rate_filtered,
                                             &state_.u_unclamped};
  size_t k = 0;
  for (const Vec3* g : groups) {
    for (int i = 0; i < kJoints && k < out.size(); ++i) out[k++] = (*g)[i];
  }
}

}  // namespace eodbench
