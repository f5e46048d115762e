// Backlash by MuJoCo's recipe (bench/plant/plant_model.h): two coincident hinges per joint,
// the link-side one limited to +-play/2. The play swings across exactly the play, impacts
// dissipate, gravity keeps a loaded link on one flank, and the encoder reads the link.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "bench/io/input_error.h"
#include "bench/plant/mujoco_model.h"
#include "bench/plant/plant.h"
#include "bench/plant/plant_model.h"
#include "bench/runner/experiment.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

PlantEffects Backlash(double play_deg) {
  PlantEffects e;
  e.backlash_deg = Vec3::Constant(play_deg);
  return e;
}

ModelPtr BacklashModel(double play_deg) {
  return BuildBacklashModel(testing::ModelPath(), Vec3::Constant(play_deg * kDeg));
}

// Link angle minus gearbox output: the play taken, rad.
Vec3 Play(const Plant& p) { return p.q() - p.GearboxAngle(); }

double KineticEnergy(const mjModel& m, const mjData& d) {
  std::vector<mjtNum> mass(static_cast<size_t>(m.nv * m.nv));
  mj_fullM(&m, mass.data(), d.qM);
  double e = 0.0;
  for (int a = 0; a < m.nv; ++a) {
    for (int b = 0; b < m.nv; ++b) e += 0.5 * d.qvel[a] * mass[a * m.nv + b] * d.qvel[b];
  }
  return e;
}

TEST(BacklashModel, SplitsEachJointIntoAMotorHingeAndALimitedPlayHinge) {
  ModelPtr rigid = LoadModel(testing::ModelPath());
  ModelPtr model = BacklashModel(1.0);
  ASSERT_EQ(model->nv, 6);
  ASSERT_EQ(model->nu, 3);
  const PlantLayout layout = ReadPlantLayout(*model);
  for (int i = 0; i < kJoints; ++i) {
    const JointLayout& j = layout[i];
    ASSERT_TRUE(j.split());
    const int motor = mj_name2id(model.get(), mjOBJ_JOINT, kMotorJointNames[i]);
    const int link = mj_name2id(model.get(), mjOBJ_JOINT, kJointNames[i]);
    EXPECT_EQ(model->jnt_dofadr[motor], j.motor_dof);
    EXPECT_EQ(model->jnt_bodyid[motor], model->jnt_bodyid[link]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(model->jnt_axis[3 * motor + k], model->jnt_axis[3 * link + k]);
      EXPECT_EQ(model->jnt_pos[3 * motor + k], model->jnt_pos[3 * link + k]);
    }
    // The motor side carries what the rigid joint carried; the play hinge nothing.
    EXPECT_EQ(model->dof_armature[j.motor_dof], rigid->dof_armature[i]);
    EXPECT_EQ(model->dof_damping[j.motor_dof], rigid->dof_damping[i]);
    EXPECT_EQ(model->dof_frictionloss[j.motor_dof], rigid->dof_frictionloss[i]);
    EXPECT_EQ(model->dof_armature[j.link_dof], 0.0);
    EXPECT_EQ(model->dof_damping[j.link_dof], 0.0);
    EXPECT_EQ(model->dof_frictionloss[j.link_dof], 0.0);
    EXPECT_TRUE(model->jnt_limited[link]);
    EXPECT_NEAR(j.half_play, 0.5 * kDeg, 1e-15);
    EXPECT_EQ(model->actuator_trnid[2 * j.actuator], motor);
  }
  EXPECT_THROW(ReadPlantParameters(*model), std::invalid_argument) << "not a nominal model";
}

TEST(BacklashModel, ABadModelFileIsAnInputError) {
  EXPECT_THROW(BuildBacklashModel("/nonexistent/arm.xml", Vec3::Constant(kDeg)), InputError);
}

TEST(Backlash, ResetPutsEachLoadedLinkOnItsGravityFlankAtExactlyTheGivenAngle) {
  ModelPtr model = BacklashModel(1.0);
  Plant plant(*model, 0.0, 0.001, Backlash(1.0));
  const Vec3 q0(10 * kDeg, 30 * kDeg, 60 * kDeg);
  plant.Reset(q0);
  EXPECT_EQ(plant.q(), q0);
  // q1 turns about the vertical: no gravity torque, middle of the play. q2 and q3 carry the
  // arm in front of them: gravity pulls them down, onto the lower flank.
  EXPECT_EQ(Play(plant)[0], 0.0);
  EXPECT_NEAR(Play(plant)[1], -0.5 * kDeg, 1e-15);
  EXPECT_NEAR(Play(plant)[2], 0.5 * kDeg, 1e-15) << "q3's axis is +y: down is +";
}

TEST(Backlash, RepeatedReversalsSwingTheLinkAcrossThePlayAndNoFurther) {
  // q1 driven by a slow +-12 V sine: each reversal carries the link across the gap.
  for (double play : {0.5, 1.0, 3.0}) {
    ModelPtr model = BacklashModel(play);
    Plant plant(*model, 0.0, 0.001, Backlash(play));
    plant.Reset(Vec3(0, 90 * kDeg, 90 * kDeg));
    const double period = 2.0;
    double low = 1e9, high = -1e9;
    for (int k = 0; k < 20000; ++k) {
      const double t = k * 0.001;
      plant.Command(Vec3(12 * std::sin(2 * std::numbers::pi * t / period), 0, 0));
      plant.Step();
      ASSERT_EQ(plant.FailureReason(), "");
      if (t > period) {
        low = std::min(low, Play(plant)[0]);
        high = std::max(high, Play(plant)[0]);
      }
    }
    const double range = (high - low) / kDeg;
    EXPECT_NEAR(range, play, 0.02 * play) << "play " << play;
    std::printf("play %.1f deg: range %.5f deg (%+.2f %%)\n", play, range,
                100 * (range / play - 1));
  }
}

TEST(Backlash, BangBangReversalsOvershootTheFlankOnlyByTheLimitsSoftness) {
  // +-12 V square waves slam the link into the flanks at ~0.6 rad/s. MuJoCo's limit is a
  // critically damped spring with time constant tc = 2 ms (its minimum, 2 timesteps), so the
  // link presses in by about v tc / e before it is stopped: a property of the soft limit, not
  // of the play. Between impacts, at the end of each half-period, it sits on the flank.
  ModelPtr model = BacklashModel(1.0);
  Plant plant(*model, 0.0, 0.001, Backlash(1.0));
  plant.Reset(Vec3(0, 90 * kDeg, 90 * kDeg));
  const JointLayout& j = plant.layout()[0];
  double low = 1e9, high = -1e9, settled_low = 1e9, settled_high = -1e9, impact = 0.0;
  for (int r = 0; r < 100; ++r) {
    plant.Command(Vec3(r % 2 ? -12 : 12, 0, 0));
    for (int k = 0; k < 100; ++k) {
      const double before = plant.data().qpos[j.link_qpos], v = plant.data().qvel[j.link_dof];
      plant.Step();
      const double now = plant.data().qpos[j.link_qpos];
      if (std::abs(before) < j.half_play && std::abs(now) >= j.half_play) {
        impact = std::max(impact, std::abs(v));
      }
      if (r > 1) {
        low = std::min(low, now);
        high = std::max(high, now);
      }
    }
    if (r > 1) {
      settled_low = std::min(settled_low, Play(plant)[0]);
      settled_high = std::max(settled_high, Play(plant)[0]);
    }
  }
  EXPECT_NEAR((settled_high - settled_low) / kDeg, 1.0, 0.001);
  const double overshoot = 0.5 * ((high - low) - 2 * j.half_play);
  const double softness = impact * 0.002 / std::exp(1.0);
  EXPECT_GT(overshoot, 0.5 * softness);
  EXPECT_LT(overshoot, 2.0 * softness);
  std::printf(
      "bang-bang: impacts at %.3f rad/s, overshoot %.4f deg per flank (v tc / e = %.4f deg)\n",
      impact, overshoot / kDeg, softness / kDeg);
}

TEST(Backlash, AThousandReversalsGiveNoNaNAndNoEnergyGain) {
  // The mechanical energy can only have come from the voltage: the work of the actuator's
  // voltage term, gain N u (q_end - q_start) for each held u, bounds it (back-EMF, damping,
  // friction and the limit only take energy out). And the swings do not grow.
  ModelPtr model = BacklashModel(1.0);
  Plant plant(*model, 0.0, 0.001, Backlash(1.0));
  plant.Reset(Vec3(0, 90 * kDeg, 90 * kDeg));
  const JointLayout& j = plant.layout()[0];
  const double torque_per_volt = plant.model().actuator_gear[6 * j.actuator] *
                                 plant.model().actuator_gainprm[mjNGAIN * j.actuator];
  const double e0 = KineticEnergy(plant.model(), plant.data());
  double work = 0.0, first_peak = 0.0, last_peak = 0.0;
  for (int r = 0; r < 1000; ++r) {
    const double u = r % 2 ? -12.0 : 12.0;
    plant.Command(Vec3(u, 0, 0));
    const double start = plant.data().qpos[j.motor_qpos];
    for (int k = 0; k < 100; ++k) {
      plant.Step();
      ASSERT_EQ(plant.FailureReason(), "") << "reversal " << r;
      const double e = KineticEnergy(plant.model(), plant.data());
      if (r < 100) first_peak = std::max(first_peak, e);
      if (r >= 900) last_peak = std::max(last_peak, e);
    }
    work += torque_per_volt * u * (plant.data().qpos[j.motor_qpos] - start);
    for (int v = 0; v < plant.model().nv; ++v) ASSERT_TRUE(std::isfinite(plant.data().qvel[v]));
    ASSERT_LE(KineticEnergy(plant.model(), plant.data()) - e0, work) << "reversal " << r;
  }
  EXPECT_LE(last_peak, 1.01 * first_peak);
  EXPECT_GT(work, 0.0);
}

TEST(Backlash, AnImpactConservesMomentumAndLosesEnergy) {
  // The link alone coasts across the gap into a motor side at rest, nothing else acting on
  // q1's hinges (no voltage term, back-EMF, damping or drag; q2 and q3 rigid and held): the
  // generalized momentum of the motor hinge, J_a v_motor + M_l v_link, is conserved and the
  // kinetic energy can only drop.
  ModelPtr model = BuildBacklashModel(testing::ModelPath(), Vec3(1.0 * kDeg, 0.0, 0.0));
  const PlantLayout layout = ReadPlantLayout(*model);
  UseEulerWithEmfDamping(*model, layout);  // as the plant steps it
  const JointLayout& j = layout[0];
  model->actuator_gainprm[mjNGAIN * j.actuator] = 0.0;
  model->dof_damping[j.motor_dof] = 0.0;
  model->dof_frictionloss[j.motor_dof] = 0.0;
  DataPtr d = MakeData(*model);
  d->qpos[layout[1].motor_qpos] = 90 * kDeg;
  d->qpos[layout[2].motor_qpos] = 90 * kDeg;
  d->qvel[j.link_dof] = 0.5;  // rad/s, the link only
  mj_forward(model.get(), d.get());
  std::vector<mjtNum> mass(static_cast<size_t>(model->nv * model->nv));
  mj_fullM(model.get(), mass.data(), d->qM);
  const double rotor = model->dof_armature[j.motor_dof];
  const double link = mass[j.link_dof * model->nv + j.link_dof];
  const double momentum0 = link * 0.5, energy0 = KineticEnergy(*model, *d);
  ASSERT_NEAR(energy0, 0.5 * link * 0.25, 1e-12);
  bool hit = false;
  for (int k = 0; k < 200; ++k) {
    mj_step(model.get(), d.get());
    hit = hit || std::abs(d->qpos[j.link_qpos]) >= j.half_play;
  }
  mj_forward(model.get(), d.get());
  ASSERT_TRUE(hit);
  const double v_motor = d->qvel[j.motor_dof], v_link = v_motor + d->qvel[j.link_dof];
  EXPECT_NEAR(rotor * v_motor + link * v_link, momentum0, 1e-3 * momentum0);
  EXPECT_GT(v_motor, 0.0) << "the motor side was pushed";
  EXPECT_LT(KineticEnergy(*model, *d), energy0);
  std::printf("impact: kinetic energy %.5f J -> %.5f J\n", energy0, KineticEnergy(*model, *d));
}

TEST(Backlash, AGravityLoadedLinkStaysOnOneFlankUnlessTheTorqueReverses) {
  for (double eta : {1.0, 0.4}) {
    PlantEffects e = Backlash(1.0);
    e.worm_efficiency = Vec3::Constant(eta);
    ModelPtr model = BacklashModel(1.0);
    // q2 raised and lowered slowly around 30 deg: gravity always pulls the link down.
    Plant plant(*model, 0.0, 0.001, e);
    plant.Reset(Vec3(0, 30 * kDeg, 60 * kDeg));
    for (int k = 0; k < 8000; ++k) {
      plant.Command(Vec3(0, 12 * std::sin(2 * std::numbers::pi * k * 0.001 / 4.0), 0));
      plant.Step();
      ASSERT_NEAR(Play(plant)[1], -0.5 * kDeg, 0.02 * kDeg) << "eta " << eta << " t " << k * 0.001;
      ASSERT_NEAR(Play(plant)[2], 0.5 * kDeg, 0.02 * kDeg) << "eta " << eta << " t " << k * 0.001;
    }
    // Up over the top: gravity's torque on q2 changes sign near 90 deg, and only then does
    // the link cross to the other flank.
    Plant over(*model, 0.0, 0.001, e);
    over.Reset(Vec3(0, 60 * kDeg, 0));
    const int link_dof = over.layout()[1].link_dof;
    double reversed_at = 0.0, crossed_at = 0.0;
    for (int k = 0; k < 5000; ++k) {
      over.Command(Vec3(0, 12, 0));
      over.Step();
      if (reversed_at == 0.0 && over.data().qfrc_bias[link_dof] < 0) reversed_at = over.q()[1];
      if (reversed_at == 0.0) {
        ASSERT_NEAR(Play(over)[1], -0.5 * kDeg, 0.02 * kDeg) << "before gravity reverses";
      }
      if (crossed_at == 0.0 && Play(over)[1] > 0) crossed_at = over.q()[1];
    }
    EXPECT_NEAR(reversed_at, 90 * kDeg, 0.5 * kDeg);
    EXPECT_GT(crossed_at, reversed_at);
    EXPECT_NEAR(Play(over)[1], 0.5 * kDeg, 0.02 * kDeg) << "ends on the other flank";
  }
}

TEST(Backlash, EulerWithTheBackEmfAsDampingReproducesTheImplicitIntegrator) {
  // UseEulerWithEmfDamping on the rigid model: the same open-loop voltages as a long run.
  ModelPtr implicit = LoadModel(testing::ModelPath());
  ModelPtr euler = CopyModel(*implicit);
  UseEulerWithEmfDamping(*euler, ReadPlantLayout(*euler));
  ASSERT_EQ(euler->opt.integrator, mjINT_EULER);
  Plant a(*implicit, 10.0, 0.001), b(*euler, 10.0, 0.001);
  const Vec3 q0(90 * kDeg, 120 * kDeg, 90 * kDeg);
  a.Reset(q0);
  b.Reset(q0);
  for (int k = 0; k < 20000; ++k) {
    const double t = k * 0.001;
    const Vec3 u(12 * std::sin(t), 8 * std::sin(1.3 * t), -10 * std::sin(0.7 * t));
    a.Command(u);
    b.Command(u);
    a.Step();
    b.Step();
  }
  EXPECT_GT((a.q() - q0).cwiseAbs().maxCoeff(), 10 * kDeg) << "it moved";
  EXPECT_LT((a.q() - b.q()).cwiseAbs().maxCoeff(), 1e-3 * kDeg);
}

TEST(Backlash, TheTraceAndTheSensorsReadTheLinkAngle) {
  // A replayed run through the runner: its trace is the link angle of a plant stepped by hand.
  const nlohmann::json json = {
      {"model", testing::ModelPath().string()},
      {"duration", 2.0},
      {"initial_pose", {90, 30, 60}},
      {"sensors", "ideal"},
      {"plant", {{"backlash_deg", 2.0}}},
      {"reference", {{"type", "steps"}, {"table", {{{"t", 0}, {"q", {90, 30, 60}}}}}}},
      {"voltages", {{0, 12, -6, 6}, {1, -12, 6, -6}}}};
  const PreparedScenario prepared =
      PrepareScenario(ParseScenario(json, "backlash.json", testing::SourceDir()));
  ASSERT_NE(prepared.backlash_model, nullptr);
  const ExperimentRun run = RunExperiment(prepared, "replay");
  ASSERT_EQ(run.result.status, RunStatus::kOk) << run.result.failure_reason;

  Plant plant(*prepared.backlash_model, 0.0, 0.001, prepared.scenario.plant);
  plant.Reset(Vec3(90, 30, 60) * kDeg);
  const Trace& trace = run.result.trace;
  bool gap_seen = false;
  for (size_t r = 0; r < trace.rows(); ++r) {
    ASSERT_EQ(trace.q[r], plant.q()) << "row " << r;
    if (trace.sample[r]) {
      ASSERT_EQ(trace.q_measured[r], plant.q()) << "ideal sensors, row " << r;
    }
    gap_seen = gap_seen || (plant.q() - plant.GearboxAngle()).cwiseAbs().maxCoeff() > 0.5 * kDeg;
    if (r + 1 == trace.rows()) break;
    plant.Command(trace.u[r]);
    plant.Step();
  }
  EXPECT_TRUE(gap_seen) << "the link and the gearbox output did differ";
}

TEST(Backlash, PlantRefusesAModelWithoutThePlayHinges) {
  ModelPtr rigid = LoadModel(testing::ModelPath());
  EXPECT_THROW(Plant(*rigid, 0.0, 0.001, Backlash(1.0)), std::invalid_argument);
  ModelPtr split = BacklashModel(1.0);
  EXPECT_THROW(Plant(*split, 0.0, 0.001), std::invalid_argument);
}

}  // namespace
}  // namespace eodbench
