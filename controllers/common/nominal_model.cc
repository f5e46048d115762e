#include "controllers/common/nominal_model.h"

#include <Eigen/Geometry>

namespace eodbench {
namespace {

// Inertia of a solid sphere of `mass` about its centre.
Eigen::Matrix3d SphereInertia(double mass, double radius) {
  return Eigen::Matrix3d::Identity() * (0.4 * mass * radius * radius);
}

}  // namespace

NominalModel::NominalModel(const PlantParameters& parameters) : parameters_(parameters) {
  for (int i = 0; i < kJoints; ++i) {
    const LinkParameters& link = parameters.links[i];
    bodies_[i] = Body{link.pos,
                      link.quat.normalized().toRotationMatrix(),
                      link.axis.normalized(),
                      link.mass,
                      link.com,
                      link.inertia};
  }
  const PayloadParameters& payload = parameters.payload;
  if (payload.mass > 0.0) {
    // Parallel-axis merge of the sphere into the last link: one rigid body.
    Body& last = bodies_[kJoints - 1];
    const double m = last.mass + payload.mass;
    const Eigen::Vector3d c = (last.mass * last.com + payload.mass * payload.pos) / m;
    const Eigen::Vector3d d_link = last.com - c;
    const Eigen::Vector3d d_payload = payload.pos - c;
    const Eigen::Matrix3d shift_link =
        last.mass *
        (d_link.squaredNorm() * Eigen::Matrix3d::Identity() - d_link * d_link.transpose());
    const Eigen::Matrix3d shift_payload =
        payload.mass *
        (d_payload.squaredNorm() * Eigen::Matrix3d::Identity() - d_payload * d_payload.transpose());
    last.inertia =
        last.inertia + shift_link + SphereInertia(payload.mass, payload.radius) + shift_payload;
    last.mass = m;
    last.com = c;
  }
}

// World-frame recursive Newton-Euler. Gravity enters as an upward acceleration of the base.
Vec3 NominalModel::Rnea(const Vec3& q, const Vec3& qdot, const Vec3& qddot,
                        const Eigen::Vector3d& gravity) const noexcept {
  std::array<Eigen::Vector3d, kJoints> origin, z, r, force, torque;
  std::array<Eigen::Matrix3d, kJoints> rot;

  Eigen::Matrix3d parent_rot = Eigen::Matrix3d::Identity();
  Eigen::Vector3d parent_origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d w = Eigen::Vector3d::Zero();   // angular velocity
  Eigen::Vector3d dw = Eigen::Vector3d::Zero();  // angular acceleration
  Eigen::Vector3d a_origin = -gravity;           // linear acceleration of the origin

  for (int i = 0; i < kJoints; ++i) {
    const Body& b = bodies_[i];
    const Eigen::Vector3d offset = parent_rot * b.pos;
    origin[i] = parent_origin + offset;
    a_origin += dw.cross(offset) + w.cross(w.cross(offset));
    const Eigen::Matrix3d frame = parent_rot * b.rot;  // before the joint turns
    z[i] = frame * b.axis;
    rot[i] = frame * Eigen::AngleAxisd(q[i], b.axis).toRotationMatrix();

    const Eigen::Vector3d w_parent = w;
    w = w_parent + z[i] * qdot[i];
    dw = dw + z[i] * qddot[i] + w_parent.cross(z[i] * qdot[i]);

    r[i] = rot[i] * b.com;
    const Eigen::Vector3d a_com = a_origin + dw.cross(r[i]) + w.cross(w.cross(r[i]));
    const Eigen::Matrix3d inertia_world = rot[i] * b.inertia * rot[i].transpose();
    force[i] = b.mass * a_com;
    torque[i] = inertia_world * dw + w.cross(inertia_world * w);

    parent_rot = rot[i];
    parent_origin = origin[i];
  }

  Vec3 tau;
  Eigen::Vector3d f_child = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_child = Eigen::Vector3d::Zero();
  for (int i = kJoints - 1; i >= 0; --i) {
    // Moments about this body's origin.
    Eigen::Vector3d n = torque[i] + r[i].cross(force[i]) + n_child;
    if (i + 1 < kJoints) n += (origin[i + 1] - origin[i]).cross(f_child);
    const Eigen::Vector3d f = force[i] + f_child;
    tau[i] = z[i].dot(n);
    f_child = f;
    n_child = n;
  }
  return tau;
}

Mat3 NominalModel::MassMatrix(const Vec3& q) const noexcept {
  Mat3 m;
  const Eigen::Vector3d no_gravity = Eigen::Vector3d::Zero();
  for (int j = 0; j < kJoints; ++j) {
    m.col(j) = Rnea(q, Vec3::Zero(), Vec3::Unit(j), no_gravity);
  }
  // Symmetric by construction; average away round-off so callers may rely on it exactly.
  return 0.5 * (m + m.transpose());
}

Vec3 NominalModel::CoriolisTimesRate(const Vec3& q, const Vec3& qdot) const noexcept {
  return Rnea(q, qdot, Vec3::Zero(), Eigen::Vector3d::Zero());
}

Vec3 NominalModel::Gravity(const Vec3& q) const noexcept {
  return Rnea(q, Vec3::Zero(), Vec3::Zero(), parameters_.gravity);
}

Vec3 NominalModel::InverseDynamics(const Vec3& q, const Vec3& qdot,
                                   const Vec3& qddot) const noexcept {
  return Rnea(q, qdot, qddot, parameters_.gravity);
}

Vec3 NominalModel::TorquePerVolt() const noexcept {
  Vec3 k;
  for (int i = 0; i < kJoints; ++i) k[i] = parameters_.motors[i].JointTorquePerVolt();
  return k;
}

Mat3 NominalModel::VoltageMassMatrix(const Vec3& q) const noexcept {
  Mat3 m = MassMatrix(q);
  for (int i = 0; i < kJoints; ++i) m(i, i) += parameters_.motors[i].armature;
  return TorquePerVolt().cwiseInverse().asDiagonal() * m;
}

Vec3 NominalModel::VoltageCoriolisTimesRate(const Vec3& q, const Vec3& qdot) const noexcept {
  Vec3 c = CoriolisTimesRate(q, qdot);
  for (int i = 0; i < kJoints; ++i) c[i] += parameters_.motors[i].JointViscous() * qdot[i];
  return c.cwiseQuotient(TorquePerVolt());
}

Vec3 NominalModel::VoltageGravity(const Vec3& q) const noexcept {
  return Gravity(q).cwiseQuotient(TorquePerVolt());
}

}  // namespace eodbench
