#ifndef EODBENCH_CONTROLLERS_COMMON_TYPES_H_
#define EODBENCH_CONTROLLERS_COMMON_TYPES_H_

#include <Eigen/Core>

namespace eodbench {

// The arm has three actuated joints: base yaw q1, shoulder q2, elbow q3.
inline constexpr int kJoints = 3;

using Vec3 = Eigen::Matrix<double, kJoints, 1>;
using Mat3 = Eigen::Matrix<double, kJoints, kJoints>;

// One row of a voltage schedule: from time t on, apply u (held until the next row).
struct VoltageRow {
  double t = 0.0;         // s
  Vec3 u = Vec3::Zero();  // V
};

// What the controller sees at a sample instant. Angles in rad, rates in rad/s, volts.
struct Measurement {
  double t = 0.0;                 // s, time of the sample
  Vec3 q = Vec3::Zero();          // rad, measured joint angles (encoder)
  Vec3 qdot = Vec3::Zero();       // rad/s, estimated joint rates (filtered difference)
  Vec3 u_applied = Vec3::Zero();  // V, the voltage actually applied since the last sample
};

// The desired motion at a sample instant.
struct Reference {
  Vec3 q = Vec3::Zero();      // rad
  Vec3 qdot = Vec3::Zero();   // rad/s
  Vec3 qddot = Vec3::Zero();  // rad/s^2
};

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_COMMON_TYPES_H_
