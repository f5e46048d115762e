// PID against values worked out longhand from the law in controllers/pid/pid.h.

#include "controllers/pid/pid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "tests/controllers/test_plant.h"

namespace eodbench {
namespace {

constexpr double kTol = 1e-12;

PidParameters TestParameters() {
  PidParameters p;
  p.kp = Vec3(100, 200, 300);
  p.ki = Vec3(10, 20, 30);
  p.kd = Vec3(1, 2, 3);
  p.derivative_time = Vec3(0.02, 0.0, 0.05);
  p.tracking_time = Vec3(0.05, 0.1, 0.2);
  return p;
}

TEST(PidTest, TwoSamplesMatchTheLawWorkedOutByHand) {
  PidController pid(TestParameters(), TestContext());
  const double ts = 0.01;
  Measurement m0;
  m0.q = Vec3(1.0, 2.0, 0.5);
  m0.qdot = Vec3(0.1, -0.2, 0.3);
  m0.u_applied = Vec3(1.0, -2.0, 3.0);
  Reference r0;
  r0.q = Vec3(1.1, 1.9, 0.5);
  pid.Reset(m0, r0);

  Measurement m1;
  m1.t = 0.01;
  m1.q = Vec3(1.01, 1.98, 0.52);
  m1.qdot = Vec3(0.2, -0.1, 0.25);
  m1.u_applied = Vec3(2.0, -3.0, 4.0);
  Reference r1;
  r1.q = Vec3(1.1, 1.95, 0.51);
  r1.qdot = Vec3(0.05, -0.02, 0.0);
  const Vec3 u1 = pid.Update(m1, r1);

  // Joint 1: a = exp(-0.01/0.02).
  const double a1 = std::exp(-0.5);
  const double v1 = a1 * 0.1 + (1 - a1) * 0.2;
  const double e1 = 1.1 - 1.01;
  const double i1 = ts * 10 * e1 + (ts / 0.05) * (2.0 - 1.0);
  const double w1 = 100 * e1 + i1 + 1 * (0.05 - v1);
  // Joint 2: no filter, v = measured rate.
  const double e2 = 1.95 - 1.98;
  const double i2 = ts * 20 * e2 + (ts / 0.1) * (-3.0 - -2.0);
  const double w2 = 200 * e2 + i2 + 2 * (-0.02 - -0.1);
  // Joint 3: a = exp(-0.01/0.05).
  const double a3 = std::exp(-0.2);
  const double v3 = a3 * 0.3 + (1 - a3) * 0.25;
  const double e3 = 0.51 - 0.52;
  const double i3 = ts * 30 * e3 + (ts / 0.2) * (4.0 - 3.0);
  const double w3 = 300 * e3 + i3 + 3 * (0.0 - v3);
  EXPECT_NEAR(u1[0], std::clamp(w1, -12.0, 12.0), kTol);
  EXPECT_NEAR(u1[1], std::clamp(w2, -12.0, 12.0), kTol);
  EXPECT_NEAR(u1[2], std::clamp(w3, -12.0, 12.0), kTol);

  std::vector<double> s(pid.Signals().size());
  pid.ReadSignals(s);
  EXPECT_NEAR(s[0], e1, kTol);
  EXPECT_NEAR(s[3], i1, kTol);
  EXPECT_NEAR(s[5], i3, kTol);
  EXPECT_NEAR(s[6], v1, kTol);
  EXPECT_NEAR(s[9], w1, kTol);

  // Second sample: joint 1 saturates (a large error), the excess of w1 is fed back next time.
  Measurement m2 = m1;
  m2.t = 0.02;
  m2.q = Vec3(0.9, 1.97, 0.53);
  m2.qdot = Vec3(0.0, 0.0, 0.1);
  m2.u_applied =
      Vec3(std::clamp(w1, -12.0, 12.0), std::clamp(w2, -12.0, 12.0), std::clamp(w3, -12.0, 12.0));
  Reference r2 = r1;
  r2.q = Vec3(1.2, 1.95, 0.51);
  const Vec3 u2 = pid.Update(m2, r2);
  const double v1b = a1 * v1 + (1 - a1) * 0.0;
  const double e1b = 1.2 - 0.9;
  const double i1b = i1 + ts * 10 * e1b + (ts / 0.05) * (m2.u_applied[0] - w1);
  const double w1b = 100 * e1b + i1b + 1 * (0.05 - v1b);
  ASSERT_GT(w1b, 12.0);
  EXPECT_EQ(u2[0], 12.0);
  const double e3b = 0.51 - 0.53;
  const double v3b = a3 * v3 + (1 - a3) * 0.1;
  const double i3b = i3 + ts * 30 * e3b + (ts / 0.2) * (m2.u_applied[2] - w3);
  EXPECT_NEAR(u2[2], std::clamp(300 * e3b + i3b + 3 * (0.0 - v3b), -12.0, 12.0), kTol);
  pid.ReadSignals(s);
  EXPECT_NEAR(s[3], i1b, kTol);
  EXPECT_NEAR(s[9], w1b, kTol);
}

// Held in saturation by a constant 1 rad error, back-calculation settles the integral
// where Ts Ki e + (Ts/T_t)(12 - w) = 0, i.e. w = 12 + T_t Ki e; without it, it grows.
TEST(PidTest, BackCalculationBoundsTheIntegralInSaturation) {
  PidParameters p;
  p.kp = Vec3::Constant(5.0);
  p.ki = Vec3::Constant(20.0);
  p.kd = Vec3::Constant(0.0);
  p.tracking_time = Vec3::Constant(0.05);
  PidController pid(p, TestContext());
  Measurement m;
  Reference r;
  r.q = Vec3::Constant(1.0);
  pid.Reset(m, r);
  for (int k = 0; k < 1000; ++k) m.u_applied = ClampVolts(pid.Update(m, r));
  const double w_expected = 12.0 + 0.05 * 20.0 * 1.0;
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_NEAR(pid.state().u_unclamped[i], w_expected, 1e-9);
    EXPECT_NEAR(pid.state().integral[i], w_expected - 5.0, 1e-9);
  }

  p.tracking_time = Vec3::Constant(100.0);  // practically no anti-windup
  PidController windup(p, TestContext());
  windup.Reset(Measurement{}, r);
  m = Measurement{};
  for (int k = 0; k < 1000; ++k) m.u_applied = ClampVolts(windup.Update(m, r));
  EXPECT_GT(windup.state().integral[0], 10 * pid.state().integral[0]);
}

TEST(PidTest, ResetSeedsTheFilterSoNothingJumps) {
  PidParameters p;
  p.kp = Vec3::Constant(0.0);
  p.ki = Vec3::Constant(0.0);
  PidController pid(p, TestContext());
  Measurement m;
  m.qdot = Vec3(0.1, 0.2, -0.3);
  Reference r;
  pid.Reset(m, r);
  const Vec3 u = pid.Update(m, r);
  const Vec3 kd = pid.parameters().kd;
  for (int i = 0; i < kJoints; ++i) EXPECT_NEAR(u[i], -kd[i] * m.qdot[i], kTol);
}

TEST(PidTest, RejectsATrackingTimeBelowThePeriod) {
  PidParameters p;
  p.tracking_time = Vec3::Constant(0.005);
  try {
    PidController pid(p, TestContext());
    FAIL() << "accepted tracking_time < Ts";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tracking_time"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace eodbench
