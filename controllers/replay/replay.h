#ifndef EODBENCH_CONTROLLERS_REPLAY_REPLAY_H_
#define EODBENCH_CONTROLLERS_REPLAY_REPLAY_H_

#include <string>
#include <vector>

#include "controllers/common/controller.h"

namespace eodbench {

// Not a control law: applies a logged voltage schedule open loop, u(t) = u_k for
// t_k <= t < t_(k+1); before the first row it applies 0 V, after the last it holds the last
// row. For checking the model against voltages recorded on a real arm.
class ReplayController final : public Controller {
 public:
  // rows sorted by strictly increasing t; throws std::invalid_argument otherwise.
  explicit ReplayController(std::vector<VoltageRow> rows);

  void Reset(const Measurement& measurement, const Reference& reference) override;
  Vec3 Update(const Measurement& measurement, const Reference& reference) noexcept override;
  std::span<const SignalInfo> Signals() const override { return {}; }
  void ReadSignals(std::span<double>) const noexcept override {}

 private:
  std::vector<VoltageRow> rows_;
  size_t next_ = 0;  // index of the first row not yet reached
};

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_REPLAY_REPLAY_H_
