#ifndef EODBENCH_BENCH_METRICS_TOOL_KINEMATICS_H_
#define EODBENCH_BENCH_METRICS_TOOL_KINEMATICS_H_

// Forward kinematics of the EOD-3 arm (models/eod3.xml): where the gripper (site `ee`, the
// forearm's tip) is for joint angles q, in the world frame, in metres. Pure; no MuJoCo. A test
// (tests/bench/tool_kinematics_test.cc) checks it against MuJoCo's site_xpos of the model.
//
// Geometry (models/README.md): base yaw q1 about +z at the origin; shoulder q2 at
// (0, 0, h) about −y, so positive q2 raises the upper arm (length a); elbow q3 at the upper
// arm's tip about +y, so positive q3 folds the forearm (length b) down. The upper arm's
// elevation above the horizontal is q2, the forearm's q2 − q3. With the reach
//   r(q) = a cos q2 + b cos(q2 − q3)                                         [m]
// the tool is at
//   p(q) = ( r cos q1,  r sin q1,  h + a sin q2 + b sin(q2 − q3) )           [m]

#include <array>

namespace eodbench {

struct ArmGeometry {
  double shoulder_height = 0.1;  // m, h: the shoulder joint above the base joint
  double upper_arm = 0.3;        // m, a: shoulder to elbow
  double forearm = 0.4;          // m, b: elbow to the tool (site `ee`)
};

using Point3 = std::array<double, 3>;  // x, y, z

// p(q) for joint angles q (rad).
Point3 ToolPosition(const std::array<double, 3>& q_rad, const ArmGeometry& arm = {});

// The same for joint angles in degrees, as traces record them.
Point3 ToolPositionDeg(const std::array<double, 3>& q_deg, const ArmGeometry& arm = {});

// |a − b| (the units of a and b).
double Distance(const Point3& a, const Point3& b);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_METRICS_TOOL_KINEMATICS_H_
