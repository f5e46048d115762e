// The arm's forward kinematics (bench/metrics/tool_kinematics.h) against MuJoCo's own site
// `ee`, and the metrics at the gripper (bench/metrics/tool_metrics.h) on synthetic traces whose
// answers are worked out here with the arm's geometry written out again, independently.
#include "bench/metrics/tool_metrics.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <vector>

#include "bench/metrics/metrics.h"
#include "bench/metrics/metrics_json.h"
#include "bench/metrics/tool_kinematics.h"
#include "bench/plant/mujoco_model.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The geometry of the brief, in the test's own words: shoulder 0.1 m above the base, upper arm
// 0.3 m at elevation q2, forearm 0.4 m at elevation q2 − q3, all turned by q1 about +z.
std::array<double, 3> TipMetres(double q1_deg, double q2_deg, double q3_deg) {
  const double up = q2_deg * kDeg, fore = (q2_deg - q3_deg) * kDeg, yaw = q1_deg * kDeg;
  const double horizontal = 0.3 * std::cos(up) + 0.4 * std::cos(fore);
  return {horizontal * std::cos(yaw), horizontal * std::sin(yaw),
          0.1 + 0.3 * std::sin(up) + 0.4 * std::sin(fore)};
}

double DistanceMm(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return 1000.0 * std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                            (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(ToolKinematics, MatchesMujocosSiteEeAtManyPoses) {
  ModelPtr model = LoadModel(testing::ModelPath());
  DataPtr data = MakeData(*model);
  const int ee = mj_name2id(model.get(), mjOBJ_SITE, "ee");
  ASSERT_GE(ee, 0);
  std::vector<std::array<double, 3>> poses = {{0, 0, 0},  {90, 0, 0},   {0, 90, 0},
                                              {0, 0, 90}, {30, 45, 60}, {-120, -30, 150}};
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> angle(-3.2, 3.2);
  for (int k = 0; k < 50; ++k) poses.push_back({angle(rng), angle(rng), angle(rng)});
  for (size_t k = 0; k < poses.size(); ++k) {
    const std::array<double, 3> q =
        k < 6 ? std::array<double, 3>{poses[k][0] * kDeg, poses[k][1] * kDeg, poses[k][2] * kDeg}
              : poses[k];
    for (int i = 0; i < 3; ++i) data->qpos[i] = q[i];
    mj_kinematics(model.get(), data.get());
    const Point3 p = ToolPosition(q);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(p[i], data->site_xpos[3 * ee + i], 1e-12) << "pose " << k << " axis " << i;
    }
  }
  // The zero pose: everything along +x, the tip at (0.7, 0, 0.1).
  const Point3 zero = ToolPosition({0, 0, 0});
  EXPECT_DOUBLE_EQ(zero[0], 0.7);
  EXPECT_DOUBLE_EQ(zero[2], 0.1);
}

TEST(ToolKinematics, AgreesWithTheTestsOwnTrigonometryInDegrees) {
  for (const std::array<double, 3>& q : {std::array<double, 3>{10, 20, 30}, {-75, 60, -40}}) {
    const Point3 p = ToolPositionDeg(q);
    const std::array<double, 3> want = TipMetres(q[0], q[1], q[2]);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], want[i], 1e-15);
  }
}

struct Signals {
  std::vector<double> t;
  std::array<std::vector<double>, 3> qd, q;
};

Signals Constant(std::size_t n, double dt, const std::array<double, 3>& qd,
                 const std::array<double, 3>& q) {
  Signals s;
  for (std::size_t i = 0; i < n; ++i) {
    s.t.push_back(static_cast<double>(i) * dt);
    for (int j = 0; j < 3; ++j) {
      s.qd[j].push_back(qd[j]);
      s.q[j].push_back(q[j]);
    }
  }
  return s;
}

std::vector<JointMetrics> Joints(const Signals& s) {
  std::vector<JointMetrics> joints(3);
  for (int j = 0; j < 3; ++j) {
    joints[j].tracking = ComputeTrackingMetrics(j + 1, s.t, s.qd[j], s.q[j]);
  }
  return joints;
}

ToolMetrics Tool(const Signals& s) {
  return ComputeToolMetrics({s.t, {s.qd[0], s.qd[1], s.qd[2]}, {s.q[0], s.q[1], s.q[2]}},
                            Joints(s));
}

TEST(ToolMetrics, AConstantJointOffsetGivesTheDistanceBetweenTheTwoPoses) {
  const std::array<double, 3> want = {30, 20, 40}, got = {29.7, 20.2, 39.6};
  const Signals s = Constant(3001, 0.001, want, got);
  const double distance = DistanceMm(TipMetres(30, 20, 40), TipMetres(29.7, 20.2, 39.6));
  ASSERT_GT(distance, 1.0);  // a few mm: the offsets are not lost in rounding
  const ToolMetrics m = Tool(s);
  EXPECT_NEAR(m.rmse, distance, 1e-9);
  // Every joint's one segment is skipped (|e| < 0.5°), so it is steady from its start.
  ASSERT_TRUE(m.steady_rmse.has_value());
  EXPECT_NEAR(*m.steady_rmse, distance, 1e-9);
  EXPECT_NEAR(m.limit_cycle, 0.0, 1e-9);
}

// q1 swings ±a about its reference, the other joints exact: the tip's error traces an arc of
// the horizontal circle of radius R, whose diameter is the chord 2 R sin a. At a yaw of 45° the
// largest per-axis range is only 2 R sin a · cos 45°: the diameter is what is reported.
TEST(ToolMetrics, TheLimitCycleIsTheDiameterOfTheTipsExcursion) {
  const double a = 0.4, q2 = 20, q3 = 50;
  Signals s = Constant(4001, 0.001, {45, q2, q3}, {45, q2, q3});
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    s.q[0][i] = 45 + a * std::sin(2 * std::numbers::pi * s.t[i] / 0.4);  // hits ±a on samples
  }
  const double reach = 0.3 * std::cos(q2 * kDeg) + 0.4 * std::cos((q2 - q3) * kDeg);
  const double chord_mm = 1000.0 * 2 * reach * std::sin(a * kDeg);
  const ToolMetrics m = Tool(s);
  EXPECT_NEAR(m.limit_cycle, chord_mm, 1e-9 * chord_mm);
  EXPECT_GT(m.limit_cycle, 1.3 * chord_mm * std::cos(45 * kDeg));
}

// Joint 1 steps by 10° and converges as 10 e^(−t/0.2); joints 2 and 3 are exact. The tool's
// steady intervals are joint 1's steady window: from its settling sample (|e| ≤ 2.5 % of 10°)
// to the end.
TEST(ToolMetrics, TheSteadyRmseUsesTheJointsSteadyWindows) {
  Signals s = Constant(3001, 0.001, {10, 30, 60}, {0, 30, 60});
  for (std::size_t i = 0; i < s.t.size(); ++i) s.q[0][i] = 10 - 10 * std::exp(-s.t[i] / 0.2);
  std::size_t settled = 0;
  while (10 - s.q[0][settled] > 0.25) ++settled;
  double integral = 0.0, all = 0.0;
  for (std::size_t i = 1; i < s.t.size(); ++i) {
    const auto e2 = [&](std::size_t k) {
      const double d = DistanceMm(TipMetres(10, 30, 60), TipMetres(s.q[0][k], 30, 60));
      return d * d;
    };
    const double piece = 0.5 * (e2(i - 1) + e2(i)) * 0.001;
    all += piece;
    if (i > settled) integral += piece;
  }
  const double length = s.t.back() - s.t[settled];
  const ToolMetrics m = Tool(s);
  EXPECT_NEAR(m.rmse, std::sqrt(all / 3.0), 1e-9);
  ASSERT_TRUE(m.steady_rmse.has_value());
  EXPECT_NEAR(*m.steady_rmse, std::sqrt(integral / length), 1e-9);
  EXPECT_LT(*m.steady_rmse, m.rmse);
}

TEST(ToolMetrics, DiameterOfPointSets) {
  EXPECT_EQ(Diameter(std::vector<Point3>{}), 0.0);
  EXPECT_EQ(Diameter(std::vector<Point3>{{1, 2, 3}}), 0.0);
  // A cube's diameter is its space diagonal, between opposite corners.
  std::vector<Point3> cube;
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z) cube.push_back({double(x), double(y), double(z)});
  EXPECT_DOUBLE_EQ(Diameter(cube), std::sqrt(3.0));
  // Against every pair, on random clouds.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Point3> cloud(200);
    for (Point3& p : cloud) p = {g(rng), 0.3 * g(rng), 2.0 * g(rng)};
    double brute = 0.0;
    for (const Point3& p : cloud)
      for (const Point3& q : cloud) brute = std::max(brute, Distance(p, q));
    EXPECT_EQ(Diameter(cloud), brute) << trial;
  }
}

TEST(ToolMetrics, RefusesMismatchedInput) {
  Signals s = Constant(10, 0.001, {0, 0, 0}, {0, 0, 0});
  const std::vector<JointMetrics> joints = Joints(s);
  s.q[2].pop_back();
  EXPECT_THROW(
      ComputeToolMetrics({s.t, {s.qd[0], s.qd[1], s.qd[2]}, {s.q[0], s.q[1], s.q[2]}}, joints),
      std::invalid_argument);
  s.q[2].push_back(0);
  EXPECT_THROW(ComputeToolMetrics({s.t, {s.qd[0], s.qd[1], s.qd[2]}, {s.q[0], s.q[1], s.q[2]}},
                                  std::span<const JointMetrics>(joints).first(2)),
               std::invalid_argument);
}

}  // namespace
}  // namespace eodbench

namespace eodbench {
namespace {

// The run's "tool" object has the key of every tool metric of the table, null for none.
TEST(ToolMetrics, JsonHasEveryToolKeyOfTheTable) {
  ToolMetrics tool;
  tool.rmse = 1.5;
  tool.limit_cycle = 0.25;
  const nlohmann::json j = tool;
  EXPECT_EQ(j,
            nlohmann::json(
                {{"tool_rmse", 1.5}, {"tool_steady_rmse", nullptr}, {"tool_limit_cycle", 0.25}}));
}

}  // namespace
}  // namespace eodbench
