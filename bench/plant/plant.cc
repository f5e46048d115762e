#include "bench/plant/plant.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace eodbench {
namespace {

// Below this speed (rad/s at the joint) a joint counts as at rest: its friction acts against
// the direction it would start to move in, not against the sign of a creeping velocity.
constexpr double kRestSpeed = 1e-3;
// With backlash, a link within this fraction of the half-play of a flank counts as on it.
constexpr double kFlankTolerance = 1e-3;

}  // namespace

long long FirstStepAtOrAfter(double t, double timestep) {
  return static_cast<long long>(std::ceil(t / timestep - 1e-9));
}

Plant::Plant(const mjModel& model, double payload_mass, double timestep,
             const PlantEffects& effects)
    : model_(CopyModel(model)),
      payload_model_(nullptr, mj_deleteModel),
      data_(nullptr, mj_deleteData),
      layout_(ReadPlantLayout(model)) {
  for (int i = 0; i < kJoints; ++i) {
    if ((effects.backlash_deg[i] > 0.0) != layout_[i].split()) {
      throw std::invalid_argument(std::string("Plant: joint ") + kJointNames[i] +
                                  (layout_[i].split() ? " has a play hinge but no backlash"
                                                      : " needs BuildBacklashModel's model"));
    }
  }
  model_->opt.timestep = timestep;
  ApplyMismatch(*model_, layout_, effects);
  if (effects.HasBacklash()) UseEulerWithEmfDamping(*model_, layout_);
  if (effects.payload_attach_at)
    attach_step_ = FirstStepAtOrAfter(*effects.payload_attach_at, timestep);
  if (attach_step_ > 0) {
    payload_model_ = CopyModel(*model_);
    SetPayloadMass(*payload_model_, payload_mass);
    SetPayloadMass(*model_, 0.0);
  } else {
    attach_step_ = -1;  // at t = 0 it is simply there
    SetPayloadMass(*model_, payload_mass);
  }
  data_ = MakeData(*model_);

  deadband_ = effects.deadband_v;
  if (effects.supply_v) {
    has_supply_ = true;
    supply_ = *effects.supply_v;
  }
  for (const TorquePulse& p : effects.disturbances) {
    pulses_.push_back({FirstStepAtOrAfter(p.t, timestep),
                       FirstStepAtOrAfter(p.t + p.duration, timestep), p.joint, p.torque});
  }
  for (int i = 0; i < kJoints; ++i) {
    worm_[i].efficiency = effects.worm_efficiency[i];
    worm_[i].drag = model_->dof_frictionloss[layout_[i].motor_dof];
  }
  has_worm_ = effects.HasWormGear();
  if (has_worm_) mass_matrix_.assign(static_cast<size_t>(model_->nv * model_->nv), 0.0);
}

void Plant::Reset(const Vec3& q0) {
  if (attached_) {
    std::swap(model_, payload_model_);
    attached_ = false;
  }
  step_ = 0;
  mj_resetData(model_.get(), data_.get());
  for (int i = 0; i < kJoints; ++i) {
    data_->qpos[layout_[i].motor_qpos] = q0[i];
    if (layout_[i].split()) data_->qpos[layout_[i].link_qpos] = 0.0;
  }
  mj_forward(model_.get(), data_.get());
  bool moved = false;
  for (int i = 0; i < kJoints; ++i) {
    const JointLayout& j = layout_[i];
    if (!j.split()) continue;
    // Gravity's generalized force on the play hinge says which flank the link rests on.
    const double load = data_->qfrc_bias[j.link_dof];
    const double play = std::abs(load) < 1e-6 ? 0.0 : (load > 0 ? -j.half_play : j.half_play);
    data_->qpos[j.link_qpos] = play;
    data_->qpos[j.motor_qpos] = q0[i] - play;
    moved = true;
  }
  if (moved) mj_forward(model_.get(), data_.get());
}

Vec3 Plant::Command(const Vec3& u) {
  Vec3 applied;
  for (int i = 0; i < kJoints; ++i) {
    const int a = layout_[i].actuator;
    const mjtNum* range = model_->actuator_ctrlrange + 2 * a;
    applied[i] = std::clamp(u[i], range[0], range[1]);
    double motor = std::abs(applied[i]) < deadband_[i] ? 0.0 : applied[i];
    if (has_supply_) motor = std::clamp(motor, -supply_[i], supply_[i]);
    data_->ctrl[a] = motor;
  }
  return applied;
}

void Plant::ApplyPulses() {
  for (const Pulse& p : pulses_) {
    const JointLayout& j = layout_[p.joint];
    data_->qfrc_applied[j.motor_dof] = 0.0;
    data_->qfrc_applied[j.link_dof] = 0.0;
  }
  for (const Pulse& p : pulses_) {
    if (step_ < p.first_step || step_ >= p.end_step) continue;
    // A torque on the link about its axis, reacted by the parent: the generalized force of
    // every hinge the link's angle is made of.
    const JointLayout& j = layout_[p.joint];
    data_->qfrc_applied[j.link_dof] += p.torque;
    if (j.split()) data_->qfrc_applied[j.motor_dof] += p.torque;
  }
}

void Plant::UpdateWormFriction() {
  mjModel* m = model_.get();
  const mjData* d = data_.get();
  const int nv = m->nv;
  // The mass matrix, bias forces and accelerations of the last mj_forward (one step old: the
  // configuration hardly moves in a step); speeds and the voltage are the current ones.
  mj_fullM(m, mass_matrix_.data(), d->qM);
  for (int i = 0; i < kJoints; ++i) {
    const WormGear& gear = worm_[i];
    if (gear.efficiency == 1.0) continue;
    const JointLayout& j = layout_[i];
    const int motor = j.motor_dof, link = j.link_dof;
    double bound = gear.drag;
    // With backlash the mesh carries torque only while the link is on a flank (the play
    // hinge at its limit, within kFlankTolerance); inside the gap, only the drag is left.
    const double play_taken = std::abs(d->qpos[j.link_qpos]);
    if (!j.split() || play_taken >= j.half_play * (1.0 - kFlankTolerance)) {
      const mjtNum* row = mass_matrix_.data() + static_cast<ptrdiff_t>(link) * nv;
      const double rotor = m->dof_armature[motor];
      const double link_inertia = row[link] - m->dof_armature[link];
      double load = d->qfrc_bias[link] - d->qfrc_applied[link];
      for (int c = 0; c < nv; ++c) {
        if (c != motor && c != link) load += row[c] * d->qacc[c];
      }
      const int a = j.actuator;
      const double gear_ratio = m->actuator_gear[6 * a];
      const double speed = d->qvel[motor];
      const double actuator = m->actuator_gainprm[mjNGAIN * a] * d->ctrl[a] +
                              m->actuator_biasprm[mjNBIAS * a + 2] * gear_ratio * speed;
      const double drive = gear_ratio * actuator - m->dof_damping[motor] * speed;
      const double share = gear.MeshShare(link_inertia, rotor);
      const double free_mesh = share * drive + (1.0 - share) * load;
      double direction;
      if (std::abs(speed) > kRestSpeed) {
        direction = speed > 0 ? 1.0 : -1.0;
      } else {
        direction = drive - load >= 0 ? 1.0 : -1.0;
      }
      bound = gear.FrictionBound(direction * free_mesh, share);
      if (j.split()) {
        // The flank the link is on can push it but not pull it: if the mesh torque would have
        // to pull, the link leaves the flank and the mesh carries nothing.
        const double flank = d->qpos[j.link_qpos] > 0 ? 1.0 : -1.0;
        const double mesh = free_mesh - share * bound * direction;
        if (mesh * flank > 0) bound = gear.drag;
      }
    }
    m->dof_frictionloss[motor] = bound;
  }
}

void Plant::Step() {
  if (step_ == attach_step_) {
    std::swap(model_, payload_model_);
    attached_ = true;
  }
  if (!pulses_.empty()) ApplyPulses();
  if (has_worm_) UpdateWormFriction();
  mj_step(model_.get(), data_.get());
  ++step_;
}

Vec3 Plant::q() const {
  Vec3 q;
  for (int i = 0; i < kJoints; ++i) {
    const JointLayout& j = layout_[i];
    q[i] =
        j.split() ? data_->qpos[j.motor_qpos] + data_->qpos[j.link_qpos] : data_->qpos[j.link_qpos];
  }
  return q;
}

Vec3 Plant::qdot() const {
  Vec3 v;
  for (int i = 0; i < kJoints; ++i) {
    const JointLayout& j = layout_[i];
    v[i] = j.split() ? data_->qvel[j.motor_dof] + data_->qvel[j.link_dof] : data_->qvel[j.link_dof];
  }
  return v;
}

Vec3 Plant::GearboxAngle() const {
  Vec3 q;
  for (int i = 0; i < kJoints; ++i) q[i] = data_->qpos[layout_[i].motor_qpos];
  return q;
}

Vec3 Plant::MotorVoltage() const {
  Vec3 u;
  for (int i = 0; i < kJoints; ++i) u[i] = data_->ctrl[layout_[i].actuator];
  return u;
}

Vec3 Plant::VoltageLimit() const {
  Vec3 limit;
  for (int i = 0; i < kJoints; ++i) {
    limit[i] = model_->actuator_ctrlrange[2 * layout_[i].actuator + 1];
  }
  return limit;
}

std::string Plant::FailureReason() const {
  // MuJoCo resets the state itself after these, so the counters are the only trace left.
  static constexpr struct {
    mjtWarning kind;
    const char* text;
  } kFatal[] = {{mjWARN_BADQACC, "MuJoCo: bad joint acceleration (the step was reset)"},
                {mjWARN_BADQVEL, "MuJoCo: bad joint velocity"},
                {mjWARN_BADQPOS, "MuJoCo: bad joint position"},
                {mjWARN_BADCTRL, "MuJoCo: bad control"}};
  for (const auto& w : kFatal) {
    if (data_->warning[w.kind].number > 0) return w.text;
  }
  for (int k = 0; k < model_->nq; ++k) {
    if (!std::isfinite(data_->qpos[k])) return "non-finite joint state";
  }
  for (int k = 0; k < model_->nv; ++k) {
    if (!std::isfinite(data_->qvel[k])) return "non-finite joint state";
  }
  return {};
}

}  // namespace eodbench
