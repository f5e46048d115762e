#ifndef EODBENCH_CONTROLLERS_COMMON_NOMINAL_MODEL_H_
#define EODBENCH_CONTROLLERS_COMMON_NOMINAL_MODEL_H_

#include <array>

#include "controllers/common/plant_parameters.h"
#include "controllers/common/types.h"

namespace eodbench {

// The analytic rigid-body model of the arm, eq. (7) of the paper without D:
//
//   M(q) q'' + C(q, q') q' + G(q) = tau            [N m]
//
// and, with the motors folded in (models/README.md, paper eq. 11 with D_T = 0):
//
//   M_T(q) q'' + C_T(q, q') q' + G_T(q) = u        [V]
//   k_u    = N K_t / R                             [N m / V], per joint
//   M_T    = (M(q) + diag(N^2 J_m)) / k_u          [V s^2 / rad]
//   C_T q' = (C(q, q') q' + N^2 (B_m + K_t K_e / R) q') / k_u
//   G_T    = G(q) / k_u
//
// The division by k_u is row-wise (each row is one joint's motor equation).
// Friction (the worm gear's Coulomb drag) is deliberately absent: no controller knows it.
//
// All terms come from a recursive Newton-Euler pass over the three links, so the model is
// exact for the MJCF it was filled from (tests/bench/nominal_model_vs_mujoco_test.cc compares it
// with MuJoCo's mj_fullM and qfrc_bias). Nothing allocates; every method is const and
// noexcept, so a controller may call it from update().
class NominalModel {
 public:
  // The payload in `parameters` is merged into the last link once, here.
  explicit NominalModel(const PlantParameters& parameters);

  const PlantParameters& parameters() const { return parameters_; }

  // Link dynamics, joint space.
  Mat3 MassMatrix(const Vec3& q) const noexcept;                           // M(q), kg m^2
  Vec3 CoriolisTimesRate(const Vec3& q, const Vec3& qdot) const noexcept;  // C(q,q')q', N m
  Vec3 Gravity(const Vec3& q) const noexcept;                              // G(q), N m
  // Inverse dynamics with gravity: M q'' + C q' + G.
  Vec3 InverseDynamics(const Vec3& q, const Vec3& qdot, const Vec3& qddot) const noexcept;

  // Voltage-space terms of eq. (11).
  Vec3 TorquePerVolt() const noexcept;                                            // k_u, N m/V
  Mat3 VoltageMassMatrix(const Vec3& q) const noexcept;                           // M_T(q)
  Vec3 VoltageCoriolisTimesRate(const Vec3& q, const Vec3& qdot) const noexcept;  // C_T q'
  Vec3 VoltageGravity(const Vec3& q) const noexcept;                              // G_T(q)

 private:
  // A link as the Newton-Euler pass wants it (payload merged into the last one).
  struct Body {
    Eigen::Vector3d pos;
    Eigen::Matrix3d rot;  // parent -> body, from the MJCF quaternion
    Eigen::Vector3d axis;
    double mass;
    Eigen::Vector3d com;
    Eigen::Matrix3d inertia;  // about com, body axes
  };

  // Joint torques for (q, q', q'') under the given gravity vector (world frame).
  Vec3 Rnea(const Vec3& q, const Vec3& qdot, const Vec3& qddot,
            const Eigen::Vector3d& gravity) const noexcept;

  PlantParameters parameters_;
  std::array<Body, kJoints> bodies_;
};

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_COMMON_NOMINAL_MODEL_H_
