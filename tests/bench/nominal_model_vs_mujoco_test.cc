// The controllers' nominal model must be MuJoCo's own rigid-body model of the MJCF.
#include <gtest/gtest.h>

#include <random>

#include "bench/plant/mujoco_model.h"
#include "controllers/common/nominal_model.h"
#include "tests/bench/test_paths.h"
#include "tests/controllers/test_plant.h"

namespace eodbench {
namespace {

double RelativeError(const Eigen::MatrixXd& ours, const Eigen::MatrixXd& theirs) {
  return (ours - theirs).norm() / std::max(theirs.norm(), 1e-12);
}

class NominalVsMujoco : public ::testing::TestWithParam<double> {};

TEST_P(NominalVsMujoco, MassBiasAndGravityAgreeAtRandomStates) {
  const double payload = GetParam();
  ModelPtr model = LoadModel(testing::ModelPath());
  SetPayloadMass(*model, payload);
  const PlantParameters parameters = ReadPlantParameters(*model);
  ASSERT_DOUBLE_EQ(parameters.payload.mass, payload);
  const NominalModel nominal(parameters);
  DataPtr data = MakeData(*model);

  std::mt19937_64 rng(20240708);
  std::uniform_real_distribution<double> angle(-3.2, 3.2), rate(-3.0, 3.0);
  double worst_m = 0, worst_bias = 0, worst_g = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Vec3 q, v;
    for (int i = 0; i < kJoints; ++i) {
      q[i] = angle(rng);
      v[i] = rate(rng);
      data->qpos[i] = q[i];
      data->qvel[i] = v[i];
    }
    mj_forward(model.get(), data.get());
    Eigen::Matrix<double, kJoints, kJoints, Eigen::RowMajor> full;
    mj_fullM(model.get(), full.data(), data->qM);
    Mat3 mujoco_m = full;
    for (int i = 0; i < kJoints; ++i) mujoco_m(i, i) -= model->dof_armature[i];
    const Vec3 bias(data->qfrc_bias[0], data->qfrc_bias[1], data->qfrc_bias[2]);

    // Gravity alone: the same state at rest.
    for (int i = 0; i < kJoints; ++i) data->qvel[i] = 0;
    mj_forward(model.get(), data.get());
    const Vec3 gravity(data->qfrc_bias[0], data->qfrc_bias[1], data->qfrc_bias[2]);

    worst_m = std::max(worst_m, RelativeError(nominal.MassMatrix(q), mujoco_m));
    worst_bias = std::max(
        worst_bias, RelativeError(nominal.CoriolisTimesRate(q, v) + nominal.Gravity(q), bias));
    worst_g = std::max(worst_g, RelativeError(nominal.Gravity(q), gravity));
  }
  EXPECT_LE(worst_m, 1e-9);
  EXPECT_LE(worst_bias, 1e-9);
  EXPECT_LE(worst_g, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Payload, NominalVsMujoco, ::testing::Values(0.0, 10.0),
                         [](const auto& info) { return info.param == 0 ? "none" : "10kg"; });

TEST(PlantParameters, MotorFiguresFollowFromSpec) {
  ModelPtr model = LoadModel(testing::ModelPath());
  const PlantParameters p = ReadPlantParameters(*model);
  const double kt = 12.0 / (2.0 * M_PI);
  const double r = 12.0 * kt / 20.0;
  for (const MotorParameters& m : p.motors) {
    EXPECT_DOUBLE_EQ(m.gear, 20.0);
    EXPECT_NEAR(m.torque_per_volt, kt / r, 1e-12);
    EXPECT_NEAR(m.emf_damping, kt * kt / r, 1e-12);
    EXPECT_NEAR(m.armature, 400 * 0.05, 1e-12);
    EXPECT_NEAR(m.damping, 400 * 0.02, 1e-12);
    EXPECT_NEAR(m.frictionloss, 20.0, 1e-12);
    EXPECT_NEAR(m.JointTorquePerVolt() * 12.0, 400.0, 1e-9);        // stall torque at the joint
    EXPECT_NEAR(m.gear * m.gear * m.emf_damping, 1273.2395, 1e-3);  // back-EMF damping
    EXPECT_DOUBLE_EQ(m.voltage_limit, 12.0);
  }
  EXPECT_DOUBLE_EQ(p.payload.mass, 0.0);
  EXPECT_DOUBLE_EQ(p.payload.radius, 0.05);
  EXPECT_DOUBLE_EQ(model->opt.timestep, 0.001);
  EXPECT_EQ(model->opt.integrator, mjINT_IMPLICIT);
}

// The controller tests type the plant in by hand (tests/controllers/test_plant.h: no MuJoCo
// there); that copy must be the MJCF's, or those tests check the laws on another arm.
TEST(NominalVsMujoco, HandTypedTestPlantIsTheMjcf) {
  ModelPtr model = LoadModel(testing::ModelPath());
  const PlantParameters mjcf = ReadPlantParameters(*model);
  const PlantParameters typed = TestPlantParameters();
  constexpr double kTol = 1e-12;
  for (int i = 0; i < kJoints; ++i) {
    const LinkParameters& a = mjcf.links[i];
    const LinkParameters& b = typed.links[i];
    EXPECT_LT((a.pos - b.pos).norm(), kTol) << "link " << i;
    EXPECT_LT(std::abs(a.quat.angularDistance(b.quat)), kTol) << "link " << i;
    EXPECT_LT((a.axis - b.axis).norm(), kTol) << "link " << i;
    EXPECT_NEAR(a.mass, b.mass, kTol) << "link " << i;
    EXPECT_LT((a.com - b.com).norm(), kTol) << "link " << i;
    EXPECT_LT((a.inertia - b.inertia).norm(), kTol) << "link " << i;
    const MotorParameters& m = mjcf.motors[i];
    const MotorParameters& n = typed.motors[i];
    EXPECT_NEAR(m.gear, n.gear, kTol) << "motor " << i;
    EXPECT_NEAR(m.torque_per_volt, n.torque_per_volt, kTol) << "motor " << i;
    EXPECT_NEAR(m.emf_damping, n.emf_damping, kTol) << "motor " << i;
    EXPECT_NEAR(m.armature, n.armature, kTol) << "motor " << i;
    EXPECT_NEAR(m.damping, n.damping, kTol) << "motor " << i;
    EXPECT_NEAR(m.frictionloss, n.frictionloss, kTol) << "motor " << i;
    EXPECT_NEAR(m.voltage_limit, n.voltage_limit, kTol) << "motor " << i;
  }
  EXPECT_LT((mjcf.gravity - typed.gravity).norm(), kTol);
  EXPECT_NEAR(mjcf.payload.mass, typed.payload.mass, kTol);
}

}  // namespace
}  // namespace eodbench
