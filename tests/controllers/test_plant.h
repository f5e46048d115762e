#ifndef EODBENCH_TESTS_CONTROLLERS_TEST_PLANT_H_
#define EODBENCH_TESTS_CONTROLLERS_TEST_PLANT_H_

// The EOD-3 plant of models/README.md, typed in by hand (no MJCF, no MuJoCo), for the
// controller tests (tests/bench checks that it is the MJCF's); the closed loop on the nominal
// model itself is the conformance library's NominalPlant.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "controllers/common/nominal_model.h"
#include "controllers/common/plant_parameters.h"
#include "controllers/conformance/nominal_plant.h"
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

inline ControllerContext TestContext() {
  return ControllerContext{&TestModel(), kTestControlPeriod};
}

// The deterministic generator and the nominal plant of the conformance library.
using TestRandom = SplitMix;

// Clamp to the motors' range, as the plant's ctrlrange does.
inline Vec3 ClampVolts(const Vec3& u, double limit = 12.0) {
  return u.cwiseMax(-limit).cwiseMin(limit);
}

}  // namespace eodbench

#endif  // EODBENCH_TESTS_CONTROLLERS_TEST_PLANT_H_
