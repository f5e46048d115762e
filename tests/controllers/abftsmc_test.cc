// ABFTSMC against values worked out longhand from eqs. (14)-(32) as read in
// controllers/abftsmc/abftsmc.h.

#include "controllers/abftsmc/abftsmc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tests/controllers/test_plant.h"

namespace eodbench {
namespace {

constexpr double kTol = 1e-12;

TEST(AbftsmcTest, DefaultsAreTable3) {
  AbftsmcController c(AbftsmcParameters{}, TestContext());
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

// A plant of motors only (massless links): M_T = N^2 J_m / k_u = 20 / (20 * 20/12) = 0.6
// V s^2/rad on the diagonal and 0 elsewhere, C_T q' = c q' with
// c = (N^2 B_m + N^2 K_t K_e / R) / k_u = (8 + 400 * 10/pi) / (400/12) = 38.43718634205488
// V s/rad, G_T = 0. Every number below follows from these by arithmetic a person can redo.
ControllerContext MotorsOnlyContext() {
  static const NominalModel model = [] {
    PlantParameters p = TestPlantParameters();
    for (LinkParameters& link : p.links) {
      link.mass = 0.0;
      link.inertia.setZero();
    }
    return NominalModel(p);
  }();
  return ControllerContext{&model, kTestControlPeriod};
}

// Expected values worked out by hand (with a calculator, to 16 digits) from the equations of
// controllers/abftsmc/abftsmc.h, on the motors-only plant above. Per joint i:
//   e1 = qd - q,  e2 = qd' + lambda e1 - q',  p = |e1|^delta sign(e1),  s = e2 + a e1 + b p
//   r  = qd'' + (lambda + a) e1' + b delta |e1|^(delta-1) e1' + h s + K tanh(s/phi)
//   u  = 0.6 r + 38.43718634205488 q'
// then Theta from sign(dq) sign(du), m = 0.6, and the adaptive laws with projection onto
// [0.1, 1.02] x the initial gains. E.g. joint 1 at sample 1: e1 = 1.76 - 1.61 = 0.15,
// e2 = 0.02 + 40 * 0.15 - 0.03 = 5.99, p = 0.15^1.2 = 0.10263831433779, s = 5.99 + 5 * 0.15 +
// 1.5 p = 6.8939574715067, ... u = 0.6 * 15.08466207105922 + 38.437... * 0.03 = 10.2039128329.
struct Expected {
  double e1, s, u, alpha, beta, eta, k, theta;
};

void ExpectSample(const AbftsmcController& c, const Vec3& u, const Expected (&joint)[3]) {
  std::vector<double> sig(c.Signals().size());
  c.ReadSignals(sig);
  for (int i = 0; i < kJoints; ++i) {
    const Expected& x = joint[i];
    EXPECT_NEAR(u[i], x.u, kTol) << "u" << i + 1;
    EXPECT_NEAR(sig[0 + i], x.e1, kTol) << "error" << i + 1;
    EXPECT_NEAR(sig[3 + i], x.s, kTol) << "s" << i + 1;
    EXPECT_NEAR(sig[6 + i], x.alpha, kTol) << "alpha_hat" << i + 1;
    EXPECT_NEAR(sig[9 + i], x.beta, kTol) << "beta_hat" << i + 1;
    EXPECT_NEAR(sig[12 + i], x.eta, kTol) << "eta_hat" << i + 1;
    EXPECT_NEAR(sig[15 + i], x.k, kTol) << "k_hat" << i + 1;
    EXPECT_EQ(sig[18 + i], x.theta) << "theta" << i + 1;
  }
}

TEST(AbftsmcTest, TwoSamplesMatchValuesWorkedOutByHand) {
  AbftsmcParameters p;
  p.lambda = Vec3(40, 30, 20);
  p.delta = Vec3(1.2, 1.5, 1.0);
  p.k0 = Vec3(12, 10, 8);
  p.eta0 = Vec3(0.5, 0.8, 1.1);
  p.alpha0 = Vec3(5, 4, 3);
  p.beta0 = Vec3(1.5, 2.0, 2.5);
  p.learning_rate = 300.0;
  p.tanh_width = 0.7;
  p.gain_max_factor = 1.02;  // low enough that the projection acts within two samples
  AbftsmcController c(p, MotorsOnlyContext());

  Measurement m0;
  m0.q = Vec3(1.6, 2.1, 1.5);
  m0.u_applied = Vec3(1.0, 2.0, -1.0);
  Reference r0;
  r0.q = Vec3(1.75, 2.05, 1.5);
  c.Reset(m0, r0);

  // Sample 1: dq and du give Theta = (+1, -1, kept +1 since du3 = 0).
  Measurement m1;
  m1.t = 0.01;
  m1.q = Vec3(1.61, 2.09, 1.502);
  m1.qdot = Vec3(0.03, -0.02, 0.01);
  m1.u_applied = Vec3(3.0, 5.0, -1.0);
  Reference r1;
  r1.q = Vec3(1.76, 2.04, 1.49);
  r1.qdot = Vec3(0.02, -0.01, 0.005);
  r1.qddot = Vec3(0.1, 0.2, -0.3);
  const Vec3 u1 = c.Update(m1, r1);
  const Expected sample1[3] = {
      {0.15, 6.8939574715066865, 10.203912832897178, 5.020250007749801, 1.5138561777384456, 0.51,
       12.24, +1},  // eta and K hit 1.02 x their initial values
      {-0.05, -1.7123606797749917, -7.17328703847644, 3.9944992988864456, 1.9987700058386184,
       0.6458875388202514, 9.911340473384458, -1},
      {-0.012, -0.3110000000000003, -2.079902801744198, 3.002731825930603, 2.502731825930603,
       1.1067176, 8.009011315993241, +1},
  };
  ExpectSample(c, u1, sample1);

  // Sample 2 uses the adapted gains; Theta = (-1: dq < 0, du > 0; kept -1: dq = 0; +1).
  Measurement m2 = m1;
  m2.t = 0.02;
  m2.q = Vec3(1.605, 2.09, 1.503);
  m2.qdot = Vec3(-0.01, 0.0, 0.012);
  m2.u_applied = Vec3(4.0, 6.0, 0.5);
  Reference r2 = r1;
  r2.q = Vec3(1.77, 2.03, 1.48);
  const Vec3 u2 = c.Update(m2, r2);
  const Expected sample2[3] = {
      {0.165, 7.632548150446085, 10.188357632587545, 4.995257456590483, 1.4964257767340998, 0.05,
       11.943000000200911, -1},  // eta falls to its lower bound 0.1 x 0.5
      {-0.06, -2.0790457576980947, -6.809657416420515, 3.989353175273084, 1.997509468138016,
       0.42135059698885696, 9.80390742542844, -1},
      {-0.023, -0.5936256639928055, -3.5359966559852216, 3.009492656604894, 2.509492656604894,
       1.122, 8.037579070738035, +1},
  };
  ExpectSample(c, u2, sample2);
}

TEST(AbftsmcTest, ZeroLearningRateKeepsTable3Gains) {
  AbftsmcParameters p;
  p.learning_rate = 0.0;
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
  AbftsmcParameters p;
  p.tanh_width = 1e-4;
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
