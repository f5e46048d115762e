#ifndef EODBENCH_CONTROLLERS_COMMON_PLANT_PARAMETERS_H_
#define EODBENCH_CONTROLLERS_COMMON_PLANT_PARAMETERS_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "controllers/common/types.h"

namespace eodbench {

// One rigid link of the serial chain, in the frame of its own body (MuJoCo's convention:
// the body frame sits at `pos`/`quat` in the parent's frame, and the revolute joint turns
// it about `axis` through its origin).
struct LinkParameters {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();             // m, body origin in parent frame
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();  // body orientation in parent
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // joint axis in body frame, unit
  double mass = 0.0;                                         // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();             // m, centre of mass in body frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();         // kg m^2, about the COM, body axes
};

// The payload: a solid sphere rigidly fixed to the last link (experiment 3).
struct PayloadParameters {
  double mass = 0.0;                              // kg, 0 = absent
  double radius = 0.05;                           // m
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();  // m, centre in the last link's frame
};

// One wiper motor + worm gearbox, described at the joint (see models/README.md).
struct MotorParameters {
  double gear = 20.0;          // N, joint angle = motor angle / N
  double torque_per_volt = 0;  // N m/V at the motor shaft, K_t/R
  double emf_damping = 0;      // N m s/rad at the motor shaft, K_t K_e/R
  double armature = 0;         // kg m^2 at the joint, N^2 J_m
  double damping = 0;          // N m s/rad at the joint, N^2 B_m
  double frictionloss = 0;     // N m at the joint, Coulomb drag of the worm gear
  double voltage_limit = 12;   // V, |u| <= voltage_limit

  // Joint torque per volt of armature voltage: k_u = N K_t / R.
  double JointTorquePerVolt() const { return gear * torque_per_volt; }
  // Total viscous coefficient at the joint: N^2 (B_m + K_t K_e / R).
  double JointViscous() const { return damping + gear * gear * emf_damping; }
};

// Everything the nominal model needs, filled from the MJCF by bench/ (one source of truth).
struct PlantParameters {
  std::array<LinkParameters, kJoints> links;
  PayloadParameters payload;
  std::array<MotorParameters, kJoints> motors;
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);  // m/s^2, world frame
};

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_COMMON_PLANT_PARAMETERS_H_
