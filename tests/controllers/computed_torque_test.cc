// The README's worked example against its law written out longhand.

#include "controllers/computed_torque/computed_torque.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/controllers/test_plant.h"

namespace eodbench {
namespace {

TEST(ComputedTorqueTest, OneSampleMatchesTheLawWorkedOutByHand) {
  ComputedTorqueParameters p;
  p.kp = Vec3(100, 200, 300);
  p.kd = Vec3(20, 25, 30);
  ComputedTorqueController c(p, TestContext());
  Measurement m;
  m.q = Vec3(0.3, 1.9, 1.2);
  m.qdot = Vec3(0.1, -0.2, 0.05);
  Reference r;
  r.q = Vec3(0.31, 1.88, 1.21);
  r.qdot = Vec3(0.05, -0.1, 0.0);
  r.qddot = Vec3(0.2, -0.1, 0.3);
  c.Reset(m, r);
  const Vec3 u = c.Update(m, r);

  const NominalModel& model = TestModel();
  const Mat3 mt = model.VoltageMassMatrix(m.q);
  const Vec3 ct = model.VoltageCoriolisTimesRate(m.q, m.qdot);
  const Vec3 gt = model.VoltageGravity(m.q);
  const double kp[3] = {100, 200, 300}, kd[3] = {20, 25, 30};
  double a[3];
  for (int i = 0; i < 3; ++i) {
    a[i] = r.qddot[i] + kd[i] * (r.qdot[i] - m.qdot[i]) + kp[i] * (r.q[i] - m.q[i]);
  }
  for (int i = 0; i < 3; ++i) {
    const double w = mt(i, 0) * a[0] + mt(i, 1) * a[1] + mt(i, 2) * a[2] + ct[i] + gt[i];
    EXPECT_NEAR(u[i], std::clamp(w, -12.0, 12.0), 1e-12) << "joint " << i + 1;
  }
}

}  // namespace
}  // namespace eodbench
