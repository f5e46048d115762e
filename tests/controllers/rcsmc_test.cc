// RCSMC against values worked out longhand from the law in controllers/rcsmc/rcsmc.h.

#include "controllers/rcsmc/rcsmc.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "tests/controllers/test_plant.h"

namespace eodbench {
namespace {

constexpr double kTol = 1e-12;

// The estimation error of the current-form ESO evolves by (I - L C) Phi; all three of its
// eigenvalues must sit at exp(-w_o T), for a slow and a fast observer.
TEST(RcsmcTest, EsoGainsPutTheTriplePoleAtTheMappedBandwidth) {
  for (double bandwidth : {5.0, 40.0, 300.0}) {
    const double t = 0.01;
    const Eigen::Vector3d l = DiscreteEsoGains(bandwidth, t);
    Eigen::Matrix3d phi;
    phi << 1, t, t * t / 2, 0, 1, t, 0, 0, 1;
    const Eigen::Matrix3d lc = l * Eigen::RowVector3d(1, 0, 0);
    const Eigen::Matrix3d a = (Eigen::Matrix3d::Identity() - lc) * phi;
    // Characteristic polynomial z^3 + c2 z^2 + c1 z + c0 from the invariants of a.
    const double c2 = -a.trace();
    const double c1 = 0.5 * (a.trace() * a.trace() - (a * a).trace());
    const double c0 = -a.determinant();
    const double b = std::exp(-bandwidth * t);
    EXPECT_NEAR(c2, -3 * b, 1e-12) << bandwidth;
    EXPECT_NEAR(c1, 3 * b * b, 1e-12) << bandwidth;
    EXPECT_NEAR(c0, -b * b * b, 1e-12) << bandwidth;
    // ... and for a small period the gains approach the continuous (3w, 3w^2, w^3) T.
    const Eigen::Vector3d small = DiscreteEsoGains(bandwidth, 1e-7) / 1e-7;
    EXPECT_NEAR(small[0] / (3 * bandwidth), 1.0, 1e-4);
    EXPECT_NEAR(small[1] / (3 * bandwidth * bandwidth), 1.0, 1e-4);
    EXPECT_NEAR(small[2] / (bandwidth * bandwidth * bandwidth), 1.0, 1e-4);
  }
}

TEST(RcsmcTest, OneSampleMatchesTheLawWorkedOutByHand) {
  RcsmcParameters p;
  p.c = Vec3(8, 12, 15);
  p.k1 = Vec3(5, 6, 7);
  p.k2 = Vec3(1.5, 2.5, 3.5);
  p.rho = Vec3(0.3, 0.5, 0.7);
  p.observer_bandwidth = Vec3(20, 35, 50);
  RcsmcController rcsmc(p, TestContext());
  const NominalModel& model = TestModel();
  const double t = 0.01;

  Measurement m0;
  m0.q = Vec3(1.6, 2.1, 1.5);
  m0.qdot = Vec3(0.05, -0.1, 0.02);
  m0.u_applied = Vec3(0.5, 1.5, -0.7);
  Reference r0;
  r0.q = Vec3(1.7, 2.0, 1.55);
  rcsmc.Reset(m0, r0);
  const Mat3 mass0 = model.VoltageMassMatrix(m0.q);

  Measurement m1;
  m1.t = 0.01;
  m1.q = Vec3(1.601, 2.098, 1.5003);
  m1.qdot = Vec3(0.08, -0.15, 0.04);
  m1.u_applied = Vec3(3.0, -2.0, 1.0);
  Reference r1;
  r1.q = Vec3(1.72, 2.01, 1.49);
  r1.qdot = Vec3(0.1, -0.05, 0.2);
  r1.qddot = Vec3(0.3, 0.1, -0.4);
  const Vec3 u = rcsmc.Update(m1, r1);
  const Mat3 mass1 = model.VoltageMassMatrix(m1.q);

  const double c[3] = {8, 12, 15}, k1[3] = {5, 6, 7}, k2[3] = {1.5, 2.5, 3.5};
  const double rho[3] = {0.3, 0.5, 0.7}, wo[3] = {20, 35, 50};
  std::vector<double> signals(rcsmc.Signals().size());
  rcsmc.ReadSignals(signals);
  for (int i = 0; i < kJoints; ++i) {
    // Reset state.
    const double b0_old = 1.0 / mass0(i, i);
    const double z1 = m0.q[i], z2 = m0.qdot[i], z3 = -b0_old * m0.u_applied[i];
    // Prediction with the applied voltage, correction with the new angle.
    const double acc = z3 + b0_old * m1.u_applied[i];
    const double p1 = z1 + t * z2 + t * t / 2 * acc;
    const double p2 = z2 + t * acc;
    const double beta = std::exp(-wo[i] * t);
    const double l1 = 1 - beta * beta * beta;
    const double l2 = 3 * (1 - beta) * (1 - beta) * (1 + beta) / (2 * t);
    const double l3 = (1 - beta) * (1 - beta) * (1 - beta) / (t * t);
    const double innovation = m1.q[i] - p1;
    const double z1n = p1 + l1 * innovation, z2n = p2 + l2 * innovation, z3n = z3 + l3 * innovation;
    // Control.
    const double e = r1.q[i] - m1.q[i];
    const double edot = r1.qdot[i] - m1.qdot[i];
    const double s = edot + c[i] * e;
    const double term = (s > 0 ? 1 : -1) * std::pow(std::abs(s), rho[i]);
    const double w = mass1(i, i) * (r1.qddot[i] + c[i] * edot - z3n + k1[i] * s + k2[i] * term);
    EXPECT_NEAR(u[i], std::clamp(w, -12.0, 12.0), kTol) << "joint " << i + 1;
    EXPECT_NEAR(signals[0 + i], e, kTol);
    EXPECT_NEAR(signals[3 + i], s, kTol);
    EXPECT_NEAR(signals[6 + i], z1n, kTol);
    EXPECT_NEAR(signals[9 + i], z2n, kTol);
    EXPECT_NEAR(signals[12 + i], z3n, 1e-9);  // z3 ~ 1e2..1e3: relative 1e-12
  }
}

// On an exact double integrator with a constant f and b0 (the ESO's own model), the
// estimate converges to f from a wrong start, whatever the voltage does.
TEST(RcsmcTest, ObserverFindsTheDisturbanceOfItsOwnModel) {
  // Joint 1 at this pose: M_T,11 depends on q2, q3 only; keep them fixed.
  RcsmcController rcsmc(RcsmcParameters{}, TestContext());
  const Vec3 q = Vec3(0.0, 1.0, 0.5);
  const double b0 = 1.0 / TestModel().VoltageMassMatrix(q)(0, 0);
  const double f = -0.7;  // rad/s^2
  Measurement m;
  m.q = q;
  Reference r;
  r.q = q;
  rcsmc.Reset(m, r);  // z3 = 0 at reset, wrong by 0.7
  double position = q[0], rate = 0.0;
  for (int k = 0; k < 300; ++k) {
    const double u = 0.3 * std::sin(0.05 * k);  // V, any bounded input
    // Exact ZOH step of q'' = f + b0 u.
    m.u_applied[0] = u;
    position += 0.01 * rate + 0.5e-4 * (f + b0 * u);
    rate += 0.01 * (f + b0 * u);
    m.q[0] = position;
    m.qdot[0] = rate;
    rcsmc.Update(m, r);
  }
  EXPECT_NEAR(rcsmc.state().z3[0], f, 1e-9);
  EXPECT_NEAR(rcsmc.state().z2[0], rate, 1e-9);
}

}  // namespace
}  // namespace eodbench
