#ifndef EODBENCH_TESTS_BENCH_FAILING_CONTROLLER_H_
#define EODBENCH_TESTS_BENCH_FAILING_CONTROLLER_H_

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "controllers/common/controller.h"

namespace eodbench::testing {

// Finite volts until `fail_at` (s), then `bad` volts on q2 (NaN for a non-finite command),
// and from then on its second signal, "probe", is infinite: for the runner's divergence checks.
class FailingController final : public Controller {
 public:
  FailingController(double fail_at, double bad) : fail_at_(fail_at), bad_(bad) {}
  void Reset(const Measurement&, const Reference&) override {}
  Vec3 Update(const Measurement& m, const Reference&) noexcept override {
    signal_ = m.t >= fail_at_ ? std::numeric_limits<double>::infinity() : m.t;
    return m.t >= fail_at_ ? Vec3(1.0, bad_, 1.0) : Vec3(1.0, 1.0, 1.0);
  }
  std::span<const SignalInfo> Signals() const override { return signals_; }
  void ReadSignals(std::span<double> out) const noexcept override {
    out[0] = 0.0;
    out[1] = signal_;
  }

 private:
  double fail_at_, bad_;
  double signal_ = 0.0;
  std::vector<SignalInfo> signals_ = {{"zero", "1", "always 0"},
                                      {"probe", "s", "t, then infinite from fail_at on"}};
};

}  // namespace eodbench::testing

#endif  // EODBENCH_TESTS_BENCH_FAILING_CONTROLLER_H_
