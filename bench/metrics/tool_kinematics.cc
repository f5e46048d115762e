#include "bench/metrics/tool_kinematics.h"

#include <cmath>
#include <numbers>

namespace eodbench {

Point3 ToolPosition(const std::array<double, 3>& q_rad, const ArmGeometry& arm) {
  const double q1 = q_rad[0], q2 = q_rad[1], forearm_elevation = q_rad[1] - q_rad[2];
  const double reach = arm.upper_arm * std::cos(q2) + arm.forearm * std::cos(forearm_elevation);
  return {reach * std::cos(q1), reach * std::sin(q1),
          arm.shoulder_height + arm.upper_arm * std::sin(q2) +
              arm.forearm * std::sin(forearm_elevation)};
}

Point3 ToolPositionDeg(const std::array<double, 3>& q_deg, const ArmGeometry& arm) {
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  return ToolPosition({q_deg[0] * kRadPerDeg, q_deg[1] * kRadPerDeg, q_deg[2] * kRadPerDeg}, arm);
}

double Distance(const Point3& a, const Point3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

}  // namespace eodbench
