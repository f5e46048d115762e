// Deadband, supply, latency, the mismatch scales, torque pulses and the payload appearing:
// each moves a replayed trace (or a sensor stream) exactly as its definition in
// models/README.md says. Plus: with every effect at its "off" value, nothing changes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "bench/io/json_reader.h"
#include "bench/metrics/metrics_json.h"
#include "bench/plant/mujoco_model.h"
#include "bench/plant/plant.h"
#include "bench/runner/experiment.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
using nlohmann::json;

// A replay scenario at (90, 120, 90) with `voltages` rows [t, u1, u2, u3], plus `extra` keys.
json ReplayScenario(const json& voltages, const json& extra = json::object(),
                    double duration = 2.0) {
  json s = {{"model", testing::ModelPath().string()},
            {"duration", duration},
            {"initial_pose", {90, 120, 90}},
            {"sensors", "ideal"},
            {"reference", {{"type", "steps"}, {"table", {{{"t", 0}, {"q", {90, 120, 90}}}}}}},
            {"voltages", voltages}};
  for (const auto& [key, value] : extra.items()) s[key] = value;
  return s;
}

RunResult Replay(const json& scenario) {
  const PreparedScenario prepared =
      PrepareScenario(ParseScenario(scenario, "effects.json", testing::SourceDir()));
  ExperimentRun run = RunExperiment(prepared, "replay");
  EXPECT_EQ(run.result.status, RunStatus::kOk) << run.result.failure_reason;
  return std::move(run.result);
}

// Bit for bit the same true motion.
void ExpectSameMotion(const Trace& a, const Trace& b) {
  ASSERT_EQ(a.rows(), b.rows());
  for (size_t r = 0; r < a.rows(); ++r) {
    ASSERT_EQ(a.q[r], b.q[r]) << "row " << r;
    ASSERT_EQ(a.qdot[r], b.qdot[r]) << "row " << r;
  }
}

bool Moved(const Trace& t) { return (t.q.back() - t.q.front()).cwiseAbs().maxCoeff() > 0.5 * kDeg; }

TEST(Deadband, CommandsBelowItGiveZeroVoltsAndTheRestPassUnchanged) {
  // deadband [1, 1.5, 1] V: 0.8 V would turn q1 (0.8 V x 33.3 N m/V > 20 N m of drag).
  const json commanded = {{0, 0.8, -1.4, 0.5}, {0.7, 3.0, -2.5, -1.0}, {1.4, -0.99, 1.6, 12}};
  const json at_motor = {{0, 0.0, 0.0, 0.0}, {0.7, 3.0, -2.5, -1.0}, {1.4, 0.0, 1.6, 12}};
  const RunResult with =
      Replay(ReplayScenario(commanded, {{"plant", {{"deadband_v", {1, 1.5, 1}}}}}));
  const RunResult equivalent = Replay(ReplayScenario(at_motor));
  const RunResult without = Replay(ReplayScenario(commanded));
  ExpectSameMotion(with.trace, equivalent.trace);
  EXPECT_NE(with.trace.q.back(), without.trace.q.back()) << "the deadband did something";
  EXPECT_EQ(with.sample_u.front(), Vec3(0.8, -1.4, 0.5)) << "the controller is told its command";
}

TEST(Supply, TheMotorGetsTheCommandClampedToTheBattery) {
  const json commanded = {{0, 12, -12, 5}, {0.9, 11.5, -3, -11.8}};
  const json at_motor = {{0, 11, -10.5, 5}, {0.9, 11, -3, -11.8}};
  const RunResult with =
      Replay(ReplayScenario(commanded, {{"plant", {{"supply_v", {11, 10.5, 12}}}}}));
  const RunResult equivalent = Replay(ReplayScenario(at_motor));
  ExpectSameMotion(with.trace, equivalent.trace);
  EXPECT_EQ(with.sample_u.front(), Vec3(12, -12, 5));
  EXPECT_TRUE(Moved(with.trace));
}

TEST(Latency, TheControllerSeesTheEncoderStreamShiftedByDSamples) {
  // Realistic sensors with noise: the sensor chain with latency d outputs, at sample k, what
  // the chain without latency output at sample k - d (readings and rate estimates).
  for (int d : {1, 2, 3}) {
    const json sensors = {{"mode", "realistic"}, {"noise_std_deg", 0.2}, {"seed", 4}};
    json delayed_sensors = sensors;
    delayed_sensors["latency_samples"] = d;
    const json voltages = {{0, 12, -6, 4}, {1, -12, 6, -4}};
    const RunResult plain = Replay(ReplayScenario(voltages, {{"sensors", sensors}}));
    const RunResult late = Replay(ReplayScenario(voltages, {{"sensors", delayed_sensors}}));
    ExpectSameMotion(plain.trace, late.trace);  // replay: the plant does not care
    std::vector<size_t> samples;
    for (size_t r = 0; r < plain.trace.rows(); ++r) {
      if (plain.trace.sample[r]) samples.push_back(r);
    }
    ASSERT_GT(samples.size(), 100u);
    for (size_t k = d; k < samples.size(); ++k) {
      ASSERT_EQ(late.trace.q_measured[samples[k]], plain.trace.q_measured[samples[k - d]]) << k;
      ASSERT_EQ(late.trace.qdot_measured[samples[k]], plain.trace.qdot_measured[samples[k - d]])
          << k;
    }
    for (int k = 0; k < d; ++k) EXPECT_EQ(late.trace.qdot_measured[samples[k]], Vec3::Zero());
  }
}

TEST(Latency, BeforeTheFirstDelayedReadingTheControllerSeesTheArmAtRest) {
  SensorConfig config;
  config.latency_samples = 2;
  SensorModel late(config, 0.01), plain(SensorConfig{}, 0.01);
  const Vec3 q0(1.5, 2.1, 1.5);
  late.Reset(q0, Vec3::Zero());
  plain.Reset(q0, Vec3::Zero());
  Vec3 rate, plain_rate;
  const Vec3 first = plain.Sample(q0, Vec3::Zero(), &plain_rate);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(late.Sample(q0 + Vec3::Constant(0.1 * (k + 1)), Vec3::Zero(), &rate), first);
    EXPECT_EQ(rate, Vec3::Zero());
  }
}

TEST(MassScale, ScalesEachLinksGravityAndInertiaButNotThePayload) {
  ModelPtr model = LoadModel(testing::ModelPath());
  PlantEffects e;
  e.mass_scale = Vec3(1.0, 1.3, 0.8);
  Plant scaled(*model, 10.0, 0.001, e), nominal(*model, 10.0, 0.001);
  scaled.Reset(Vec3::Zero());  // everything horizontal
  nominal.Reset(Vec3::Zero());
  const double g = 9.81;
  EXPECT_NEAR(scaled.data().qfrc_bias[1], g * (1.3 * 6 * 0.15 + 0.8 * 6 * 0.5 + 10 * 0.7), 1e-9);
  EXPECT_NEAR(std::abs(scaled.data().qfrc_bias[2]), g * (0.8 * 6 * 0.2 + 10 * 0.4), 1e-9);
  EXPECT_NEAR(nominal.data().qfrc_bias[1], g * (6 * 0.15 + 6 * 0.5 + 10 * 0.7), 1e-9);
  // Without the payload, q3's diagonal of M is the forearm's inertia alone (+ armature).
  Plant bare_scaled(*model, 0.0, 0.001, e), bare(*model, 0.0, 0.001);
  bare_scaled.Reset(Vec3::Zero());
  bare.Reset(Vec3::Zero());
  auto link_inertia = [](const Plant& p) {
    std::vector<mjtNum> m(9);
    mj_fullM(&p.model(), m.data(), p.data().qM);
    return m[8] - p.model().dof_armature[2];
  };
  EXPECT_NEAR(link_inertia(bare_scaled), 0.8 * link_inertia(bare), 1e-12);
}

// Steady speed of q1 at 12 V (no gravity about it) from N K_t/R (12 - K_e N w) = N^2 B_m w + drag.
double SteadySpeed(double kt_scale, double r_scale, double damping_scale) {
  const double n = 20, kt = 12 / (2 * std::numbers::pi) * kt_scale,
               r = 12 * (kt / kt_scale) / 20 * r_scale;
  return (n * kt / r * 12 - 20) / (n * n * kt * kt / r + n * n * 0.02 * damping_scale);
}

double RunQ1AtTwelveVolts(const PlantEffects& e, double seconds, double* at = nullptr,
                          double when = 0) {
  ModelPtr model = LoadModel(testing::ModelPath());
  Plant plant(*model, 0.0, 0.001, e);
  plant.Reset(Vec3(0, 90 * kDeg, 90 * kDeg));
  plant.Command(Vec3(12, 0, 0));
  for (int k = 0; k < std::lround(seconds / 0.001); ++k) {
    if (at != nullptr && k == std::lround(when / 0.001)) *at = plant.qdot()[0];
    plant.Step();
  }
  return plant.qdot()[0];
}

TEST(MotorScales, TorqueConstantAndResistanceMoveTheSteadySpeedAsTheMotorEquationSays) {
  for (const auto& [kt, r] :
       std::vector<std::pair<double, double>>{{0.9, 1.0}, {1.0, 1.3}, {1.2, 0.8}}) {
    PlantEffects e;
    e.kt_scale = Vec3::Constant(kt);
    e.resistance_scale = Vec3::Constant(r);
    const double expected = SteadySpeed(kt, r, 1.0);
    EXPECT_NEAR(RunQ1AtTwelveVolts(e, 3.0), expected, 1e-4 * expected) << kt << " " << r;
    EXPECT_GT(std::abs(expected - SteadySpeed(1, 1, 1)), 0.01 * expected);
  }
}

TEST(MotorScales, DampingScaleMovesTheSteadySpeedAsTheMotorEquationSays) {
  PlantEffects e;
  e.damping_scale = Vec3::Constant(2.0);
  const double expected = SteadySpeed(1, 1, 2.0);
  EXPECT_NEAR(RunQ1AtTwelveVolts(e, 3.0), expected, 1e-5 * expected);
  EXPECT_GT(std::abs(expected - SteadySpeed(1, 1, 1)), 20e-5 * expected) << "distinguishable";
}

TEST(MotorScales, RotorInertiaScaleStretchesTheSpeedTransient) {
  // From rest at 12 V, q1 is first order: J w' = 380 - c w, J = s N^2 J_m + M_l. MuJoCo's
  // implicit step gives w_n = w_ss (1 - (1 + dt/tau)^-n) with tau = J / c exactly.
  ModelPtr model = LoadModel(testing::ModelPath());
  Plant probe(*model, 0.0, 0.001);
  probe.Reset(Vec3(0, 90 * kDeg, 90 * kDeg));
  std::vector<mjtNum> m(9);
  mj_fullM(&probe.model(), m.data(), probe.data().qM);
  const double link = m[0] - probe.model().dof_armature[0];
  const double kt = 12 / (2 * std::numbers::pi),
               c = 400 * kt * kt / (12 * kt / 20) + 8;  // N m s/rad
  for (double s : {1.0, 1.4}) {
    PlantEffects e;
    e.rotor_inertia_scale = Vec3::Constant(s);
    const double tau = (s * 20.0 + link) / c, when = 0.02;
    double w = 0.0;
    RunQ1AtTwelveVolts(e, 0.05, &w, when);
    const double expected = SteadySpeed(1, 1, 1) * (1 - std::pow(1 + 0.001 / tau, -when / 0.001));
    EXPECT_NEAR(w, expected, 0.005 * expected) << "scale " << s;
    std::printf("rotor inertia x%.1f: w(20 ms) = %.5f rad/s, predicted %.5f\n", s, w, expected);
  }
}

TEST(Disturbances, APulseIsATorqueAtTheJointForExactlyItsWindow) {
  // 50 N m on q1 over [1, 1.5) s is the same as 50 / (N K_t / R) = 1.5 V more at its motor.
  const json base = {{0, 3, 0, 0}};
  const json pulse = {{{"joint", 1}, {"t", 1.0}, {"duration", 0.5}, {"torque_nm", 50}}};
  const RunResult pushed = Replay(ReplayScenario(base, {{"disturbances", pulse}}));
  const RunResult plain = Replay(ReplayScenario(base));
  const RunResult volts = Replay(ReplayScenario({{0, 3, 0, 0}, {1.0, 4.5, 0, 0}, {1.5, 3, 0, 0}}));
  for (size_t r = 0; r < pushed.trace.rows(); ++r) {
    if (pushed.trace.t[r] <= 1.0) {
      ASSERT_EQ(pushed.trace.q[r], plain.trace.q[r]) << "before, row " << r;
    }
    ASSERT_NEAR(pushed.trace.q[r][0], volts.trace.q[r][0], 1e-9) << "row " << r;
  }
  EXPECT_GT(pushed.trace.q.back()[0] - plain.trace.q.back()[0], 0.5 * kDeg);
}

TEST(Disturbances, APulseBelowTheDragMovesNothing) {
  ModelPtr model = LoadModel(testing::ModelPath());
  PlantEffects e;
  e.disturbances.push_back({0, 0.1, 0.5, 15.0});  // < 20 N m
  e.disturbances.push_back({0, 0.1, 0.5, 4.0});   // overlapping pulses add: 19 N m
  Plant plant(*model, 0.0, 0.001, e);
  const Vec3 q0(0, 90 * kDeg, 90 * kDeg);
  plant.Reset(q0);
  for (int k = 0; k < 1000; ++k) plant.Step();
  EXPECT_LT(std::abs(plant.q()[0] - q0[0]), 0.001 * kDeg);
  e.disturbances.push_back({0, 0.1, 0.5, 2.0});  // 21 N m: it moves
  Plant pushed(*model, 0.0, 0.001, e);
  pushed.Reset(q0);
  for (int k = 0; k < 1000; ++k) pushed.Step();
  EXPECT_GT(std::abs(pushed.q()[0] - q0[0]), 0.01 * kDeg);
}

TEST(PayloadAttach, ThePayloadAppearsAtTheFirstStepAtOrAfterItsTime) {
  ModelPtr model = LoadModel(testing::ModelPath());
  PlantEffects e;
  e.payload_attach_at = 0.5;
  Plant plant(*model, 10.0, 0.001, e);
  plant.Reset(Vec3(0, 90 * kDeg, 90 * kDeg));  // forearm horizontal: payload 0.4 m out
  double before = 0.0;
  for (int k = 0; k < 600; ++k) {
    plant.Step();
    if (k == 499) before = plant.data().qfrc_bias[1];
    if (k == 500) {
      EXPECT_NEAR(plant.data().qfrc_bias[1] - before, 10 * 9.81 * 0.4, 1e-3);
    }
  }
  // The replayed trace: the same as without a payload up to t = 0.5 s, then not.
  const json voltages = {{0, 6, 6, -6}};
  const RunResult attached =
      Replay(ReplayScenario(voltages, {{"payload_mass", 10}, {"payload_attach_at", 0.5}}));
  const RunResult none = Replay(ReplayScenario(voltages));
  const RunResult from_start = Replay(ReplayScenario(voltages, {{"payload_mass", 10}}));
  for (size_t r = 0; r < attached.trace.rows(); ++r) {
    if (attached.trace.t[r] <= 0.5) {
      ASSERT_EQ(attached.trace.q[r], none.trace.q[r]) << "row " << r;
    }
  }
  EXPECT_NE(attached.trace.q.back(), none.trace.q.back());
  EXPECT_NE(attached.trace.q.back(), from_start.trace.q.back());
  // At t = 0 it is simply the payload from the start.
  ExpectSameMotion(
      Replay(ReplayScenario(voltages, {{"payload_mass", 10}, {"payload_attach_at", 0}})).trace,
      from_start.trace);
}

TEST(NoRegression, EveryEffectAtItsOffValueGivesTheIdealPlantBitForBit) {
  // exp2 closed loop (realistic sensors) with every key given at its "off" value.
  json scenario = ReadJsonFile(testing::ScenarioPath("exp2"));
  const PreparedScenario plain =
      PrepareScenario(ParseScenario(scenario, "exp2.json", testing::SourceDir() / "scenarios"));
  scenario["plant"] = {{"worm_efficiency", 1},  {"drag_nm", 20},         {"backlash_deg", 0},
                       {"deadband_v", 0},       {"supply_v", 12},        {"mass_scale", 1},
                       {"kt_scale", {1, 1, 1}}, {"resistance_scale", 1}, {"rotor_inertia_scale", 1},
                       {"damping_scale", 1}};
  scenario["sensors"]["latency_samples"] = 0;
  scenario["disturbances"] = json::array();
  const PreparedScenario off =
      PrepareScenario(ParseScenario(scenario, "exp2.json", testing::SourceDir() / "scenarios"));
  for (const char* controller : {"pid", "rcsmc"}) {
    const ExperimentRun a = RunExperiment(plain, controller);
    const ExperimentRun b = RunExperiment(off, controller);
    EXPECT_EQ(TraceCsv(a.result.trace, controller), TraceCsv(b.result.trace, controller))
        << controller;
    EXPECT_EQ(nlohmann::json(a.metrics).dump(), nlohmann::json(b.metrics).dump()) << controller;
  }
}

}  // namespace
}  // namespace eodbench
