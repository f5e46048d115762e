#ifndef EODBENCH_CONTROLLERS_COMMON_CONTROLLER_H_
#define EODBENCH_CONTROLLERS_COMMON_CONTROLLER_H_

#include <span>
#include <string>

#include "controllers/common/nominal_model.h"
#include "controllers/common/signals.h"
#include "controllers/common/types.h"

namespace eodbench {

// What every controller may know about the plant and the loop when it is built.
//
// Ownership: a controller keeps `model` as a pointer and reads it in every Update(), so the
// nominal model must outlive every controller built with it. The model is the controllers'
// view of the arm (links and motors, no payload, no friction, nominal constants, 12 V), never
// the simulated plant itself: bench/ decides what it holds, in one place.
struct ControllerContext {
  const NominalModel* model = nullptr;  // not owned; must outlive the controller
  double control_period = 0.01;         // s, the sample time Ts
  // The voltage schedule, for a law built from one (replay); empty for the others. Not owned:
  // a law that needs it copies it when it is built.
  std::span<const VoltageRow> schedule{};
};

// A sampled joint-space trajectory-tracking controller that outputs armature voltages.
//
// Lifecycle: construct from a parameter aggregate and a ControllerContext (throws
// ParameterError, a std::invalid_argument, naming the bad value and its range) -> Reset() once
// at t0 -> Update() every control period.
// Parameters are immutable after construction; everything that changes per sample lives in
// the controller's plain State struct, which Reset() sets.
class Controller {
 public:
  virtual ~Controller() = default;

  // seeds the state from the first measurement so that nothing jumps at t0.
  virtual void Reset(const Measurement& measurement, const Reference& reference) = 0;

  // returns the volts to hold until the next sample. real-time safe: no allocation, no
  // throw. `measurement.u_applied` is the (clamped) voltage applied since the last sample.
  virtual Vec3 Update(const Measurement& measurement, const Reference& reference) noexcept = 0;

  // the internal signals worth plotting, each with its unit and meaning, e.g. s1 in rad/s
  // (signals.h); fixed for life: the same table, at the same address, on every call.
  virtual std::span<const SignalInfo> Signals() const = 0;

  // values of those signals after the last Update(), same order; out.size() == Signals().size().
  virtual void ReadSignals(std::span<double> out) const noexcept = 0;
};

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_COMMON_CONTROLLER_H_
