// Closed loop with the nominal model itself as the plant (no MuJoCo, ideal sensors, no
// friction, no payload): M_T q'' = u - C_T q' - G_T, semi-implicit Euler at 1 ms, the
// voltage held for the 10 ms control period and clamped to +-12 V. A sanity check of the
// laws' signs and gains; tests/closed_loop/ repeats it on the MuJoCo plant.

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "bench/catalog/control_laws.h"
#include "controllers/abftsmc/abftsmc.h"
#include "controllers/rcsmc/rcsmc.h"
#include "tests/controllers/test_plant.h"

namespace eodbench {
namespace {

constexpr double kPhysicsStep = 0.001;  // s
constexpr int kSubsteps = 10;           // physics steps per control period

struct StepCase {
  std::string controller;
  double step_deg;  // added to every joint
};

void PrintTo(const StepCase& c, std::ostream* os) {
  *os << c.controller << ", step " << c.step_deg << " deg";
}

std::string CaseName(const ::testing::TestParamInfo<StepCase>& info) {
  return info.param.controller + (info.param.step_deg > 0 ? "_up" : "_down");
}

std::vector<StepCase> Cases() {
  std::vector<StepCase> cases;
  for (const std::string& name : ClosedLoopLawNames()) {
    cases.push_back({name, 10.0});
    cases.push_back({name, -10.0});
  }
  return cases;
}

class NominalStepTest : public ::testing::TestWithParam<StepCase> {};

// A 10 deg step on every joint from the exp2 start pose: within 0.25 deg by 3 s (the
// no-load speed alone needs 0.55 s) and held there until 6 s; every command in range.
TEST_P(NominalStepTest, SettlesWithinAQuarterDegreeAndHolds) {
  const LawEntry* entry = FindInCatalog(GetParam().controller);
  ASSERT_NE(entry, nullptr);
  auto controller = entry->law.make(entry->law.defaults(), TestContext());
  const Vec3 q0 = Vec3(90, 120, 90) * kDegree;
  NominalPlant plant(TestModel(), q0);
  Reference reference;
  reference.q = q0 + Vec3::Constant(GetParam().step_deg * kDegree);
  Measurement m;
  m.q = q0;
  controller->Reset(m, reference);

  constexpr double kSettleBy = 3.0, kEnd = 6.0, kBand = 0.25 * kDegree;
  double last_outside = 0.0;
  const int samples = static_cast<int>(std::lround(kEnd / kTestControlPeriod));
  for (int k = 0; k < samples; ++k) {
    m.t = k * kTestControlPeriod;
    m.q = plant.q();
    m.qdot = plant.qdot();
    const Vec3 u = controller->Update(m, reference);
    ASSERT_TRUE(u.allFinite()) << "t = " << m.t;
    ASSERT_LE(u.cwiseAbs().maxCoeff(), 12.0) << "t = " << m.t;
    m.u_applied = ClampVolts(u);
    for (int j = 1; j <= kSubsteps; ++j) {
      plant.Step(m.u_applied, kPhysicsStep);
      if ((reference.q - plant.q()).cwiseAbs().maxCoeff() > kBand) {
        last_outside = m.t + j * kPhysicsStep;
      }
    }
  }
  EXPECT_LE(last_outside, kSettleBy)
      << "still outside 0.25 deg at t = " << last_outside << " s; final error (deg) "
      << ((reference.q - plant.q()) / kDegree).transpose();
}

INSTANTIATE_TEST_SUITE_P(EveryRegisteredLaw, NominalStepTest, ::testing::ValuesIn(Cases()),
                         CaseName);

// Runs `controller` on the exp1 reference (scenarios/exp1.json, paper eq. 48) for `duration` s,
// calling `check` after every update.
template <typename Check>
void RunExp1(Controller& controller, const Vec3& disturbance, double duration, Check check) {
  auto reference_at = [](double t) {
    const double w = 1.0 / (1.5 * std::numbers::pi);
    const double a = 100 - 29 * std::cos(w * t);
    const double a1 = 29 * w * std::sin(w * t);
    const double a2 = 29 * w * w * std::cos(w * t);
    const double b = 120 + 57 * std::exp(-0.2 * t) - (286.0 / 20) * std::exp(-0.8 * t);
    const double b1 = -0.2 * 57 * std::exp(-0.2 * t) + 0.8 * (286.0 / 20) * std::exp(-0.8 * t);
    const double b2 = 0.04 * 57 * std::exp(-0.2 * t) - 0.64 * (286.0 / 20) * std::exp(-0.8 * t);
    Reference r;
    r.q = Vec3(a, b, a) * kDegree;
    r.qdot = Vec3(a1, b1, a1) * kDegree;
    r.qddot = Vec3(a2, b2, a2) * kDegree;
    return r;
  };
  const Vec3 q0 = Vec3(85, 150, 85) * kDegree;
  NominalPlant plant(TestModel(), q0, disturbance);
  Measurement m;
  m.q = q0;
  controller.Reset(m, reference_at(0));
  const int samples = static_cast<int>(std::lround(duration / kTestControlPeriod));
  for (int k = 0; k < samples; ++k) {
    m.t = k * kTestControlPeriod;
    m.q = plant.q();
    m.qdot = plant.qdot();
    const Reference r = reference_at(m.t);
    const Vec3 u = controller.Update(m, r);
    check(m, r, u);
    m.u_applied = ClampVolts(u);
    for (int j = 0; j < kSubsteps; ++j) plant.Step(m.u_applied, kPhysicsStep);
  }
}

// Every gain stays in [0.1, 10] x its initial value over exp1 with an unmodelled load, also
// with a learning rate so large that the projection is active all the time.
TEST(AbftsmcNominalTest, AdaptiveGainsStayInsideTheirBoundsOnExp1) {
  for (double learning_rate : {20.0, 1e5}) {
    AbftsmcParameters parameters;
    parameters.learning_rate = learning_rate;
    AbftsmcController controller(parameters, TestContext());
    const AbftsmcParameters& p = controller.parameters();
    bool any_at_a_bound = false;
    RunExp1(controller, Vec3(0.6, -0.6, 0.6), 30.0,
            [&](const Measurement& m, const Reference&, const Vec3& u) {
              ASSERT_TRUE(u.allFinite());
              const AbftsmcState& x = controller.state();
              const std::pair<const Vec3*, const Vec3*> gains[] = {{&x.alpha_hat, &p.alpha0},
                                                                   {&x.beta_hat, &p.beta0},
                                                                   {&x.eta_hat, &p.eta0},
                                                                   {&x.k_hat, &p.k0}};
              for (const auto& [gain, initial] : gains) {
                for (int i = 0; i < kJoints; ++i) {
                  ASSERT_GE((*gain)[i], 0.1 * (*initial)[i]) << "t = " << m.t;
                  ASSERT_LE((*gain)[i], 10.0 * (*initial)[i]) << "t = " << m.t;
                  any_at_a_bound |=
                      (*gain)[i] == 10.0 * (*initial)[i] || (*gain)[i] == 0.1 * (*initial)[i];
                }
              }
            });
    if (learning_rate > 1e4) {
      EXPECT_TRUE(any_at_a_bound) << "projection never engaged";
    }
  }
}

// The ESO's z3 estimates f in q'' = f + b0 u. Holding a set point against gravity plus a
// constant unknown load d (volts), q'' = q' = 0 at rest, so f = -b0 u = -(G_T + d) / M_T,ii.
TEST(RcsmcNominalTest, ObserverConvergesToAConstantDisturbance) {
  RcsmcController controller(RcsmcParameters{}, TestContext());
  const Vec3 q0 = Vec3(90, 120, 90) * kDegree;
  const Vec3 load(1.5, -2.0, 0.8);  // V
  NominalPlant plant(TestModel(), q0, load);
  Reference reference;
  reference.q = q0;
  Measurement m;
  m.q = q0;
  controller.Reset(m, reference);
  for (int k = 0; k < 500; ++k) {
    m.t = k * kTestControlPeriod;
    m.q = plant.q();
    m.qdot = plant.qdot();
    m.u_applied = ClampVolts(controller.Update(m, reference));
    for (int j = 0; j < kSubsteps; ++j) plant.Step(m.u_applied, kPhysicsStep);
  }
  const Mat3 mass = TestModel().VoltageMassMatrix(plant.q());
  const Vec3 gravity = TestModel().VoltageGravity(plant.q());
  for (int i = 0; i < kJoints; ++i) {
    const double expected = -(gravity[i] + load[i]) / mass(i, i);
    EXPECT_NEAR(controller.state().z3[i], expected, 1e-3 * std::abs(expected)) << "joint " << i + 1;
    EXPECT_NEAR(plant.q()[i], q0[i], 0.01 * kDegree) << "joint " << i + 1;
  }
}

}  // namespace
}  // namespace eodbench
