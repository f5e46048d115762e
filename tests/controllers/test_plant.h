#ifndef EODBENCH_TESTS_CONTROLLERS_TEST_PLANT_H_
#define EODBENCH_TESTS_CONTROLLERS_TEST_PLANT_H_

// The EOD-3 plant of SPEC 1, typed in by hand (no MJCF, no MuJoCo), for the controller
// tests; plus a minimal closed loop that uses the nominal model itself as the plant.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "controllers/common/nominal_model.h"
#include "controllers/common/plant_parameters.h"
#include "controllers/registry.h"

namespace eodbench {

inline constexpr double kTestControlPeriod = 0.01;  // s
inline constexpr double kDegree = std::numbers::pi / 180.0;

inline PlantParameters TestPlantParameters() {
  PlantParameters p;
  LinkParameters& base = p.links[0];
  base.pos = {0, 0, 0};
  base.axis = {0, 0, 1};
  base.mass = 4;
  base.com = {0, 0, 0.05};
  base.inertia = Eigen::Vector3d(0.0058333, 0.0058333, 0.005).asDiagonal();
  LinkParameters& upper = p.links[1];
  upper.pos = {0, 0, 0.1};
  upper.axis = {0, -1, 0};
  upper.mass = 6;
  upper.com = {0.15, 0, 0};
  upper.inertia = Eigen::Vector3d(0.001875, 0.0459375, 0.0459375).asDiagonal();
  LinkParameters& fore = p.links[2];
  fore.pos = {0.3, 0, 0};
  fore.axis = {0, 1, 0};
  fore.mass = 6;
  fore.com = {0.2, 0, 0};
  fore.inertia = Eigen::Vector3d(0.001875, 0.0809375, 0.0809375).asDiagonal();
  for (MotorParameters& m : p.motors) {
    m.gear = 20;
    m.torque_per_volt = 20.0 / 12.0;
    m.emf_damping = 10.0 / std::numbers::pi;
    m.armature = 20;
    m.damping = 8;
    m.frictionloss = 20;
    m.voltage_limit = 12;
  }
  return p;
}

inline const NominalModel& TestModel() {
  static const NominalModel model(TestPlantParameters());
  return model;
}

inline ControllerContext TestContext() { return ControllerContext{&TestModel(), kTestControlPeriod}; }

// Deterministic uniform numbers in [lo, hi), identical on every standard library
// (std::uniform_real_distribution is not).
class TestRandom {
 public:
  explicit TestRandom(uint64_t seed) : state_(seed) {}
  double Uniform(double lo, double hi) {
    // splitmix64
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }
  Vec3 Uniform3(double lo, double hi) { return Vec3(Uniform(lo, hi), Uniform(lo, hi), Uniform(lo, hi)); }

 private:
  uint64_t state_;
};

// The nominal model as a plant: M_T(q) q'' = u - C_T(q, q') q' - G_T(q) - d, with d a
// constant extra load in volts (0 by default), by semi-implicit Euler at `dt`.
class NominalPlant {
 public:
  NominalPlant(const NominalModel& model, const Vec3& q0, const Vec3& disturbance = Vec3::Zero())
      : model_(model), q_(q0), disturbance_(disturbance) {}

  void Step(const Vec3& u, double dt) {
    const Vec3 rhs = u - model_.VoltageCoriolisTimesRate(q_, qdot_) - model_.VoltageGravity(q_) -
                     disturbance_;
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

// Clamp to the motors' range, as the plant's ctrlrange does.
inline Vec3 ClampVolts(const Vec3& u, double limit = 12.0) {
  return u.cwiseMax(-limit).cwiseMin(limit);
}

}  // namespace eodbench

#endif  // EODBENCH_TESTS_CONTROLLERS_TEST_PLANT_H_
