#ifndef MY_CONTROLLER_SLIDING_MODE_H_
#define MY_CONTROLLER_SLIDING_MODE_H_

#include <span>
#include <string>

#include "controllers/common/controller.h"
#include "controllers/common/guards.h"
#include "controllers/common/parameters.h"

namespace my_controller {

using eodbench::Measurement;
using eodbench::Reference;
using eodbench::Vec3;

// A sliding-mode controller with a boundary layer and gravity compensation, per joint i, on
// the nominal voltage-level model M_T q'' + C_T q' + G_T = u:
//
//   e = qd - q [rad],  e' = qd' - q' [rad/s],  s = e' + lambda e [rad/s]
//   u = M_T,ii (qd'' + lambda e') + (C_T q')_i + G_T,i(q) + K sat(s / phi)     [V], clamped
//
// sat(x) = x for |x| <= 1, sign(x) beyond: inside the boundary layer |s| <= phi the switching
// term is linear (gain K/phi), which removes the chattering of sign(s) at the cost of a
// residual error of about phi/lambda. G_T compensates gravity; the back-EMF is in C_T.
// lambda [1/s], K [V], phi [rad/s].
struct SlidingModeParameters {
  Vec3 lambda = Vec3::Constant(20.0);  // 1/s
  Vec3 k = Vec3::Constant(6.0);        // V, switching gain
  Vec3 phi = Vec3::Constant(0.1);      // rad/s, boundary-layer width
};

class SlidingModeController final : public eodbench::Controller {
 public:
  using Parameters = SlidingModeParameters;
  static const eodbench::ParameterTable<SlidingModeParameters>& Table();

  SlidingModeController(const SlidingModeParameters& parameters,
                        const eodbench::ControllerContext& context);

  void Reset(const Measurement& measurement, const Reference& reference) override;
  Vec3 Update(const Measurement& measurement, const Reference& reference) noexcept override;
  std::span<const eodbench::SignalInfo> Signals() const override;
  void ReadSignals(std::span<double> out) const noexcept override;

 private:
  SlidingModeParameters parameters_;
  eodbench::CheckedContext loop_;
  Vec3 s_ = Vec3::Zero();  // rad/s, the sliding variable after the last update
};

}  // namespace my_controller

#endif  // MY_CONTROLLER_SLIDING_MODE_H_
