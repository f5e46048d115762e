#ifndef EODBENCH_CONTROLLERS_CONFORMANCE_NOMINAL_PLANT_H_
#define EODBENCH_CONTROLLERS_CONFORMANCE_NOMINAL_PLANT_H_

#include <Eigen/Cholesky>
#include <cstdint>

#include "controllers/common/nominal_model.h"

namespace eodbench {

// The nominal model as a plant, for checks that close the loop without MuJoCo:
//   M_T(q) q'' = u - C_T(q, q') q' - G_T(q) - d
// with d a constant extra load in volts (0 by default), by semi-implicit Euler at dt.
class NominalPlant {
 public:
  NominalPlant(const NominalModel& model, const Vec3& q0, const Vec3& disturbance = Vec3::Zero())
      : model_(model), q_(q0), disturbance_(disturbance) {}

  void Step(const Vec3& u, double dt) {
    const Vec3 rhs =
        u - model_.VoltageCoriolisTimesRate(q_, qdot_) - model_.VoltageGravity(q_) - disturbance_;
    const Vec3 qddot = model_.VoltageMassMatrix(q_).llt().solve(rhs);
    qdot_ += dt * qddot;
    q_ += dt * qdot_;
  }
  const Vec3& q() const { return q_; }
  const Vec3& qdot() const { return qdot_; }

 private:
  const NominalModel& model_;
  Vec3 q_;
  Vec3 qdot_ = Vec3::Zero();
  Vec3 disturbance_;
};

// Deterministic uniform numbers in [lo, hi) (splitmix64), identical on every standard library
// (std::uniform_real_distribution is not).
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}
  double Uniform(double lo, double hi) {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }
  Vec3 Uniform3(double lo, double hi) {
    const double a = Uniform(lo, hi), b = Uniform(lo, hi), c = Uniform(lo, hi);
    return Vec3(a, b, c);
  }

 private:
  std::uint64_t state_;
};

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_CONFORMANCE_NOMINAL_PLANT_H_
