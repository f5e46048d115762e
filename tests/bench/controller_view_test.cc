// The controllers stay blind to the real arm: whatever a scenario's plant keys say, the
// nominal model they are given (ControllerView, bench/runner/experiment.h) is the one of the
// unmodified MJCF, while the simulated arm really is different.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bench/runner/experiment.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

using nlohmann::json;

json Base() {
  return {{"model", testing::ModelPath().string()},
          {"duration", 1.0},
          {"initial_pose", {90, 120, 90}},
          {"payload_mass", 10},
          {"reference", {{"type", "steps"}, {"table", {{{"t", 0}, {"q", {95, 125, 95}}}}}}},
          {"voltages", {{0, 12, 0.8, -12}, {0.5, -12, 12, 0.5}}}};
}

struct KeyCase {
  std::string name;
  json extra;  // merged into Base()
};

void PrintTo(const KeyCase& c, std::ostream* os) { *os << c.name; }

std::vector<KeyCase> Keys() {
  return {
      {"worm_efficiency", {{"plant", {{"worm_efficiency", 0.4}}}}},
      {"drag_nm", {{"plant", {{"drag_nm", 10}}}}},
      {"backlash_deg", {{"plant", {{"backlash_deg", {1, 2, 1}}}}}},
      {"deadband_v", {{"plant", {{"deadband_v", 1}}}}},
      {"supply_v", {{"plant", {{"supply_v", 11}}}}},
      {"mass_scale", {{"plant", {{"mass_scale", 1.3}}}}},
      {"kt_scale", {{"plant", {{"kt_scale", 0.9}}}}},
      {"resistance_scale", {{"plant", {{"resistance_scale", 1.2}}}}},
      {"rotor_inertia_scale", {{"plant", {{"rotor_inertia_scale", 1.3}}}}},
      {"damping_scale", {{"plant", {{"damping_scale", 1.5}}}}},
      {"latency_samples", {{"sensors", {{"latency_samples", 2}}}}},
      {"disturbances",
       {{"disturbances", {{{"joint", 1}, {"t", 0.2}, {"duration", 0.3}, {"torque_nm", 50}}}}}},
      {"payload_attach_at", {{"payload_attach_at", 0.5}}},
  };
}

PreparedScenario Prepare(const json& extra) {
  json s = Base();
  for (const auto& [key, value] : extra.items()) s[key] = value;
  return PrepareScenario(ParseScenario(s, "view.json", testing::SourceDir()));
}

class ControllerView : public ::testing::TestWithParam<KeyCase> {};

TEST_P(ControllerView, APlantKeyLeavesTheNominalModelAloneButChangesTheArm) {
  const PreparedScenario ideal = Prepare(json::object());
  const PreparedScenario real = Prepare(GetParam().extra);
  const NominalModel& a = *ideal.nominal;
  const NominalModel& b = *real.nominal;

  // Motor constants and the 12 V the controllers assume.
  for (int i = 0; i < kJoints; ++i) {
    const MotorParameters& m = a.parameters().motors[i];
    const MotorParameters& n = b.parameters().motors[i];
    EXPECT_EQ(m.gear, n.gear);
    EXPECT_EQ(m.torque_per_volt, n.torque_per_volt);
    EXPECT_EQ(m.emf_damping, n.emf_damping);
    EXPECT_EQ(m.armature, n.armature);
    EXPECT_EQ(m.damping, n.damping);
    EXPECT_EQ(m.frictionloss, n.frictionloss);
    EXPECT_EQ(n.voltage_limit, 12.0);
    EXPECT_EQ(b.parameters().links[i].mass, a.parameters().links[i].mass);
  }
  EXPECT_EQ(b.parameters().payload.mass, 0.0);
  EXPECT_EQ(real.voltage_limit, Vec3::Constant(12.0));
  EXPECT_EQ(real.Context().model->parameters().gravity, a.parameters().gravity);
  // M(q), the bias forces and gravity at random states, bit for bit.
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-0.5, 0.5);
  for (int k = 0; k < 50; ++k) {
    const Vec3 q(angle(random), angle(random), angle(random));
    const Vec3 qdot(rate(random), rate(random), rate(random));
    EXPECT_EQ(b.MassMatrix(q), a.MassMatrix(q));
    EXPECT_EQ(b.CoriolisTimesRate(q, qdot), a.CoriolisTimesRate(q, qdot));
    EXPECT_EQ(b.Gravity(q), a.Gravity(q));
    EXPECT_EQ(b.VoltageMassMatrix(q), a.VoltageMassMatrix(q));
    EXPECT_EQ(b.TorquePerVolt(), a.TorquePerVolt());
  }

  // ...while the arm, or what the controller sees of it, did change.
  const ExperimentRun ideal_run = RunExperiment(ideal, "replay");
  const ExperimentRun real_run = RunExperiment(real, "replay");
  ASSERT_EQ(real_run.result.status, RunStatus::kOk) << real_run.result.failure_reason;
  const Trace& x = ideal_run.result.trace;
  const Trace& y = real_run.result.trace;
  bool differs = false;
  for (size_t r = 0; r < x.rows() && !differs; ++r) {
    differs = x.q[r] != y.q[r] || x.q_measured[r] != y.q_measured[r];
  }
  EXPECT_TRUE(differs) << GetParam().name << " had no effect on the run";
}

INSTANTIATE_TEST_SUITE_P(PlantKeys, ControllerView, ::testing::ValuesIn(Keys()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace eodbench
