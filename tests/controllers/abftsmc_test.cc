// ABFTSMC against values worked out longhand from eqs. (14)-(32) as read in
// controllers/abftsmc/abftsmc.h.

#include "controllers/abftsmc/abftsmc.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "tests/controllers/test_plant.h"

namespace eodbench {
namespace {

constexpr double kTol = 1e-12;

TEST(AbftsmcTest, DefaultsAreTable3) {
  AbftsmcController c(AbftsmcDefaults(), TestContext());
  const AbftsmcParameters& p = c.parameters();
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_EQ(p.lambda[i], 40.0);
    EXPECT_EQ(p.delta[i], 1.2);
    EXPECT_EQ(p.k0[i], 12.0);
    EXPECT_EQ(p.eta0[i], 0.5);
    EXPECT_EQ(p.alpha0[i], 5.0);
    EXPECT_EQ(p.beta0[i], 1.5);
  }
  EXPECT_EQ(p.tanh_width, 1.0);
  EXPECT_EQ(p.gain_min_factor, 0.1);
  EXPECT_EQ(p.gain_max_factor, 10.0);
}

TEST(AbftsmcTest, SechSquaredIsExactAndNeverOverflows) {
  for (double x : {0.0, 0.3, -0.3, 1.0, -2.5, 7.0}) {
    const double c = std::cosh(x);
    EXPECT_NEAR(SechSquared(x), 1.0 / (c * c), 1e-15) << x;
    // the paper's form, fine for moderate x
    const double e = std::exp(-2 * x);
    EXPECT_NEAR(SechSquared(x), 4 * e / ((1 + e) * (1 + e)), 1e-15) << x;
  }
  for (double x : {-1e3, 1e3, -1e300, 1e300}) {
    EXPECT_TRUE(std::isfinite(SechSquared(x))) << x;
    EXPECT_EQ(SechSquared(x), 0.0) << x;
  }
}

struct Gains {
  double alpha, beta, eta, k;
};

// One sample of the law, longhand, for joint i: returns r_i (the bracket of (28)) and
// advances `g` by (32). `m` = M_T,ii, `theta` the current estimate.
double Bracket(double e1, double e1_rate, double qd_rate, double q_rate, double qdd, double lambda,
               double delta, const Gains& g, double phi, double* s_out) {
  const double e2 = qd_rate + lambda * e1 - q_rate;
  const double sgn = e1 > 0 ? 1.0 : (e1 < 0 ? -1.0 : 0.0);
  const double s = e2 + g.alpha * e1 + g.beta * std::pow(std::abs(e1), delta) * sgn;
  *s_out = s;
  return qdd + (lambda + g.alpha) * e1_rate +
         g.beta * delta * std::pow(std::abs(e1), delta - 1) * e1_rate + g.eta * s +
         g.k * std::tanh(s / phi);
}

Gains Adapt(const Gains& g, double e1, double s, double delta, double m, double theta, double w,
            double phi, double ts, double lo, double hi, const Gains& g0) {
  const double sgn = e1 > 0 ? 1.0 : (e1 < 0 ? -1.0 : 0.0);
  const double ex = std::exp(-2 * s / phi);
  const double sech2 = 4 * ex / ((1 + ex) * (1 + ex));
  const double du_ds = g.eta + g.k / phi * sech2;
  Gains n;
  n.k = g.k + ts * w * e1 * theta * m * std::tanh(s / phi);
  n.eta = g.eta + ts * w * e1 * theta * m * s;
  n.alpha = g.alpha + ts * w * e1 * e1 * theta * m * du_ds;
  n.beta = g.beta + ts * w * e1 * theta * m * du_ds * std::pow(std::abs(e1), delta) * sgn;
  n.k = std::min(std::max(n.k, lo * g0.k), hi * g0.k);
  n.eta = std::min(std::max(n.eta, lo * g0.eta), hi * g0.eta);
  n.alpha = std::min(std::max(n.alpha, lo * g0.alpha), hi * g0.alpha);
  n.beta = std::min(std::max(n.beta, lo * g0.beta), hi * g0.beta);
  return n;
}

TEST(AbftsmcTest, TwoSamplesMatchTheLawWorkedOutByHand) {
  ParameterList p = AbftsmcDefaults();
  Find(p, "lambda").value = {40, 30, 20};
  Find(p, "delta").value = {1.2, 1.5, 1.0};
  Find(p, "k0").value = {12, 10, 8};
  Find(p, "eta0").value = {0.5, 0.8, 1.1};
  Find(p, "alpha0").value = {5, 4, 3};
  Find(p, "beta0").value = {1.5, 2.0, 2.5};
  Find(p, "learning_rate").value = {300.0};
  Find(p, "tanh_width").value = {0.7};
  Find(p, "gain_max_factor").value = {1.02};  // low enough that joint 1's eta saturates
  AbftsmcController c(p, TestContext());
  const NominalModel& model = TestModel();
  const double ts = 0.01, w = 300.0, phi = 0.7, lo = 0.1, hi = 1.02;
  const double lambda[3] = {40, 30, 20}, delta[3] = {1.2, 1.5, 1.0};
  const Gains g0[3] = {{5, 1.5, 0.5, 12}, {4, 2.0, 0.8, 10}, {3, 2.5, 1.1, 8}};

  Measurement m0;
  m0.q = Vec3(1.6, 2.1, 1.5);
  m0.u_applied = Vec3(1.0, 2.0, -1.0);
  Reference r0;
  r0.q = Vec3(1.75, 2.05, 1.5);
  c.Reset(m0, r0);

  // Sample 1: dq and du chosen to give Theta = (+1, -1, kept +1 since du3 = 0).
  Measurement m1;
  m1.t = 0.01;
  m1.q = Vec3(1.61, 2.09, 1.502);
  m1.qdot = Vec3(0.3, -0.2, 0.1);
  m1.u_applied = Vec3(3.0, 5.0, -1.0);
  Reference r1;
  r1.q = Vec3(1.76, 2.04, 1.49);
  r1.qdot = Vec3(0.2, -0.1, 0.05);
  r1.qddot = Vec3(0.1, 0.2, -0.3);
  const Vec3 u1 = c.Update(m1, r1);

  Gains g[3] = {g0[0], g0[1], g0[2]};
  const double theta1[3] = {+1, -1, +1};
  Vec3 bracket, s1;
  Vec3 e1;
  for (int i = 0; i < kJoints; ++i) {
    e1[i] = r1.q[i] - m1.q[i];
    bracket[i] = Bracket(e1[i], r1.qdot[i] - m1.qdot[i], r1.qdot[i], m1.qdot[i], r1.qddot[i],
                         lambda[i], delta[i], g[i], phi, &s1[i]);
  }
  const Mat3 mt1 = model.VoltageMassMatrix(m1.q);
  const Vec3 expected1 =
      mt1 * bracket + model.VoltageCoriolisTimesRate(m1.q, m1.qdot) + model.VoltageGravity(m1.q);
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_NEAR(u1[i], std::clamp(expected1[i], -12.0, 12.0), kTol) << "joint " << i + 1;
    g[i] = Adapt(g[i], e1[i], s1[i], delta[i], mt1(i, i), theta1[i], w, phi, ts, lo, hi, g0[i]);
  }
  std::vector<double> sig(c.SignalNames().size());
  c.ReadSignals(sig);
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_NEAR(sig[0 + i], e1[i], kTol);
    EXPECT_NEAR(sig[3 + i], s1[i], kTol);
    EXPECT_NEAR(sig[6 + i], g[i].alpha, kTol) << "alpha_hat" << i + 1;
    EXPECT_NEAR(sig[9 + i], g[i].beta, kTol) << "beta_hat" << i + 1;
    EXPECT_NEAR(sig[12 + i], g[i].eta, kTol) << "eta_hat" << i + 1;
    EXPECT_NEAR(sig[15 + i], g[i].k, kTol) << "k_hat" << i + 1;
    EXPECT_EQ(sig[18 + i], theta1[i]) << "theta" << i + 1;
  }
  EXPECT_EQ(g[0].eta, hi * g0[0].eta) << "test meant to exercise the projection";

  // Sample 2 uses the adapted gains; Theta = (-1: dq < 0, du > 0; kept -1: dq = 0; +1).
  Measurement m2 = m1;
  m2.t = 0.02;
  m2.q = Vec3(1.605, 2.09, 1.503);
  m2.qdot = Vec3(-0.1, 0.0, 0.12);
  m2.u_applied = Vec3(4.0, 6.0, 0.5);
  Reference r2 = r1;
  r2.q = Vec3(1.77, 2.03, 1.48);
  const Vec3 u2 = c.Update(m2, r2);
  const double theta2[3] = {-1, -1, +1};
  Vec3 bracket2, s2, e1b;
  for (int i = 0; i < kJoints; ++i) {
    e1b[i] = r2.q[i] - m2.q[i];
    bracket2[i] = Bracket(e1b[i], r2.qdot[i] - m2.qdot[i], r2.qdot[i], m2.qdot[i], r2.qddot[i],
                          lambda[i], delta[i], g[i], phi, &s2[i]);
  }
  const Mat3 mt2 = model.VoltageMassMatrix(m2.q);
  const Vec3 expected2 =
      mt2 * bracket2 + model.VoltageCoriolisTimesRate(m2.q, m2.qdot) + model.VoltageGravity(m2.q);
  c.ReadSignals(sig);
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_NEAR(u2[i], std::clamp(expected2[i], -12.0, 12.0), kTol) << "joint " << i + 1;
    const Gains n =
        Adapt(g[i], e1b[i], s2[i], delta[i], mt2(i, i), theta2[i], w, phi, ts, lo, hi, g0[i]);
    EXPECT_NEAR(sig[6 + i], n.alpha, kTol);
    EXPECT_NEAR(sig[9 + i], n.beta, kTol);
    EXPECT_NEAR(sig[12 + i], n.eta, kTol);
    EXPECT_NEAR(sig[15 + i], n.k, kTol);
    EXPECT_EQ(sig[18 + i], theta2[i]) << "theta" << i + 1;
  }
}

TEST(AbftsmcTest, ZeroLearningRateKeepsTable3Gains) {
  ParameterList p = AbftsmcDefaults();
  Find(p, "learning_rate").value = {0.0};
  AbftsmcController c(p, TestContext());
  TestRandom random(2);
  Measurement m;
  Reference r;
  c.Reset(m, r);
  for (int k = 0; k < 100; ++k) {
    m.q = random.Uniform3(-1, 1);
    m.qdot = random.Uniform3(-1, 1);
    m.u_applied = random.Uniform3(-12, 12);
    r.q = random.Uniform3(-1, 1);
    c.Update(m, r);
  }
  EXPECT_EQ(c.state().alpha_hat, Vec3::Constant(5.0));
  EXPECT_EQ(c.state().beta_hat, Vec3::Constant(1.5));
  EXPECT_EQ(c.state().eta_hat, Vec3::Constant(0.5));
  EXPECT_EQ(c.state().k_hat, Vec3::Constant(12.0));
}

// A huge surface value (an enormous error) must not overflow the sech^2 of the laws.
TEST(AbftsmcTest, HugeErrorsStayFinite) {
  ParameterList p = AbftsmcDefaults();
  Find(p, "tanh_width").value = {1e-4};
  AbftsmcController c(p, TestContext());
  Measurement m;
  Reference r;
  c.Reset(m, r);
  r.q = Vec3(1e3, -1e3, 1e2);
  m.u_applied = Vec3(12, -12, 12);
  m.q = Vec3(0.01, -0.01, 0.01);
  const Vec3 u = c.Update(m, r);
  EXPECT_TRUE(u.allFinite());
  EXPECT_TRUE(c.state().k_hat.allFinite());
  EXPECT_TRUE(c.state().alpha_hat.allFinite());
  EXPECT_TRUE(c.state().beta_hat.allFinite());
}

}  // namespace
}  // namespace eodbench
