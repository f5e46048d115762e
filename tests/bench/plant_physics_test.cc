// Hand-computed physics from models/README.md's numbers, checked on the MuJoCo plant.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bench/plant/mujoco_model.h"
#include "bench/plant/plant.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Runs `seconds` of the given schedule (t, u rows, held) open loop; returns the final q.
Vec3 OpenLoop(const mjModel& model, double timestep, const Vec3& q0,
              const std::vector<std::pair<double, Vec3>>& schedule, double seconds,
              Vec3* final_rate = nullptr) {
  Plant plant(model, 0.0, timestep);
  plant.Reset(q0);
  const long long steps = std::llround(seconds / timestep);
  size_t row = 0;
  for (long long k = 0; k < steps; ++k) {
    const double t = k * timestep;
    while (row + 1 < schedule.size() && schedule[row + 1].first <= t + 1e-12) ++row;
    plant.Command(schedule[row].second);
    plant.Step();
    EXPECT_EQ(plant.FailureReason(), "");
  }
  if (final_rate != nullptr) *final_rate = plant.qdot();
  return plant.q();
}

TEST(PlantPhysics, SteadySpeedOfBaseAt12VoltsMatchesMotorEquation) {
  ModelPtr model = LoadModel(testing::ModelPath());
  // N K_t/R (12 - K_e N w) = N^2 B_m w + F_c, solved for w.
  const double n = 20, kt = 12 / (2 * std::numbers::pi), r = 12 * kt / 20, bm = 0.02, fc = 20;
  const double expected = (n * kt / r * 12 - fc) / (n * n * kt * kt / r + n * n * bm);
  EXPECT_NEAR(expected / kDeg, 17.0, 0.05);
  Vec3 rate;
  OpenLoop(*model, 0.001, Vec3(0, 90 * kDeg, 90 * kDeg), {{0.0, Vec3(12, 0, 0)}}, 3.0, &rate);
  EXPECT_NEAR(rate[0], expected, 0.01 * expected);
}

TEST(PlantPhysics, HalvingTheTimestepChangesAThreeSecondReplayByLessThanFiftyMillidegrees) {
  ModelPtr model = LoadModel(testing::ModelPath());
  const std::vector<std::pair<double, Vec3>> schedule = {
      {0.0, Vec3(12, 6, -8)}, {1.0, Vec3(-6, 12, 4)}, {2.0, Vec3(3, -12, 12)}};
  const Vec3 q0(90 * kDeg, 120 * kDeg, 90 * kDeg);
  const Vec3 coarse = OpenLoop(*model, 0.001, q0, schedule, 3.0);
  const Vec3 fine = OpenLoop(*model, 0.0005, q0, schedule, 3.0);
  EXPECT_GT((coarse - q0).cwiseAbs().maxCoeff(), 5 * kDeg);  // it really moved
  EXPECT_LT((coarse - fine).cwiseAbs().maxCoeff(), 0.05 * kDeg);
}

TEST(PlantPhysics, CoulombDragHoldsAPoseBelowTwentyNewtonMetresAndNotOneAbove) {
  ModelPtr model = LoadModel(testing::ModelPath());
  // Upper arm vertical, forearm horizontal: gravity torque 6 * 9.81 * 0.2 = 11.8 N m on q2
  // and q3, below the 20 N m drag.
  const Vec3 held(0, 90 * kDeg, 90 * kDeg);
  const Vec3 after_held = OpenLoop(*model, 0.001, held, {{0.0, Vec3::Zero()}}, 3.0);
  EXPECT_LT((after_held - held).cwiseAbs().maxCoeff(), 0.01 * kDeg);
  // Everything horizontal: 9.81 * (6 * 0.15 + 6 * 0.5) = 38.3 N m on q2, above the drag.
  // The shorted motor brakes it hard (1273 N m s/rad), so it sinks slowly but surely:
  // (38.3 - 20) / 1281 rad/s = 0.82 deg/s.
  const Vec3 falls(0, 0, 0);
  const Vec3 after_fall = OpenLoop(*model, 0.001, falls, {{0.0, Vec3::Zero()}}, 3.0);
  EXPECT_LT(after_fall[1], -2.0 * kDeg);
  EXPECT_NEAR(after_fall[1] / 3.0, -(38.259 - 20) / 1281.24, 0.1 * 0.0143);
}

TEST(PlantPhysics, CommandsAreClampedToTheVoltageRange) {
  ModelPtr model = LoadModel(testing::ModelPath());
  Plant plant(*model, 0.0, 0.001);
  plant.Reset(Vec3::Zero());
  // The runner tells the controller this value (u_applied): the one clamp of the voltage.
  const Vec3 applied = plant.Command(Vec3(50, -50, 3));
  EXPECT_EQ(applied, Vec3(12, -12, 3));
  EXPECT_EQ(plant.data().ctrl[0], 12.0);
  EXPECT_EQ(plant.data().ctrl[1], -12.0);
  EXPECT_EQ(plant.data().ctrl[2], 3.0);
}

TEST(PlantPhysics, PayloadAddsGravityTorqueOfTenKilogramsAtTheTip) {
  ModelPtr model = LoadModel(testing::ModelPath());
  Plant bare(*model, 0.0, 0.001), loaded(*model, 10.0, 0.001);
  const Vec3 q(0, 0, 0);  // all horizontal: tip 0.7 m out
  bare.Reset(q);
  loaded.Reset(q);
  const double extra = loaded.data().qfrc_bias[1] - bare.data().qfrc_bias[1];
  EXPECT_NEAR(std::abs(extra), 10 * 9.81 * 0.7, 1e-9);
}

}  // namespace
}  // namespace eodbench
