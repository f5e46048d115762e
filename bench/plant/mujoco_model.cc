#include "bench/plant/mujoco_model.h"

#include <array>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

#include "bench/io/input_error.h"

namespace eodbench {
namespace {

int Id(const mjModel& model, mjtObj type, const char* name) {
  const int id = mj_name2id(&model, type, name);
  if (id < 0) throw std::invalid_argument(std::string("the model has no element named '") + name + "'");
  return id;
}

Eigen::Vector3d Vec(const mjtNum* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Eigen::Quaterniond Quat(const mjtNum* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }

void IgnoreWarning(const char*) {}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = IgnoreWarning; });
}

ModelPtr LoadModel(const std::filesystem::path& path) {
  InstallMujocoHandlers();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path.string(), "", "no such model file");
  }
  char error[1000] = "";
  mjModel* raw = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (raw == nullptr) {
    throw InputError(path.string(), "", std::string("MuJoCo could not compile it: ") + error);
  }
  ModelPtr model(raw, mj_deleteModel);
  try {
    ReadPlantParameters(*model);
  } catch (const std::invalid_argument& e) {
    throw InputError(path.string(), "", std::string("not an EOD-3 model: ") + e.what());
  }
  return model;
}

ModelPtr CopyModel(const mjModel& model) {
  return ModelPtr(mj_copyModel(nullptr, &model), mj_deleteModel);
}

DataPtr MakeData(const mjModel& model) { return DataPtr(mj_makeData(&model), mj_deleteData); }

PlantParameters ReadPlantParameters(const mjModel& model) {
  if (model.nq != kJoints || model.nv != kJoints || model.nu != kJoints) {
    throw std::invalid_argument("expected 3 joints and 3 actuators, found nq=" +
                                std::to_string(model.nq) + ", nu=" + std::to_string(model.nu));
  }
  PlantParameters p;
  p.gravity = Vec(model.opt.gravity);
  int parent_body = 0;  // the world
  for (int i = 0; i < kJoints; ++i) {
    const int joint = Id(model, mjOBJ_JOINT, kJointNames[i]);
    if (model.jnt_type[joint] != mjJNT_HINGE || model.jnt_dofadr[joint] != i ||
        model.jnt_qposadr[joint] != i) {
      throw std::invalid_argument(std::string("joint ") + kJointNames[i] +
                                  " must be the hinge of dof " + std::to_string(i));
    }
    const int body = model.jnt_bodyid[joint];
    if (model.body_parentid[body] != parent_body || model.body_jntnum[body] != 1) {
      throw std::invalid_argument(std::string("joint ") + kJointNames[i] +
                                  " must be the only joint of the next body in the chain");
    }
    if (Vec(model.jnt_pos + 3 * joint).norm() > 1e-12) {
      throw std::invalid_argument(std::string("joint ") + kJointNames[i] +
                                  " must sit at its body's origin");
    }
    LinkParameters& link = p.links[i];
    link.pos = Vec(model.body_pos + 3 * body);
    link.quat = Quat(model.body_quat + 4 * body);
    link.axis = Vec(model.jnt_axis + 3 * joint);
    link.mass = model.body_mass[body];
    link.com = Vec(model.body_ipos + 3 * body);
    const Eigen::Matrix3d r = Quat(model.body_iquat + 4 * body).normalized().toRotationMatrix();
    link.inertia = r * Vec(model.body_inertia + 3 * body).asDiagonal() * r.transpose();

    const int actuator = Id(model, mjOBJ_ACTUATOR, kActuatorNames[i]);
    if (model.actuator_trntype[actuator] != mjTRN_JOINT ||
        model.actuator_trnid[2 * actuator] != joint ||
        model.actuator_gaintype[actuator] != mjGAIN_FIXED ||
        model.actuator_biastype[actuator] != mjBIAS_AFFINE ||
        model.actuator_dyntype[actuator] != mjDYN_NONE || !model.actuator_ctrllimited[actuator]) {
      throw std::invalid_argument(std::string("actuator ") + kActuatorNames[i] +
                                  " must be a <general> fixed-gain, affine-bias, ctrl-limited "
                                  "actuator on joint " + kJointNames[i]);
    }
    const mjtNum* bias = model.actuator_biasprm + mjNBIAS * actuator;
    if (bias[0] != 0 || bias[1] != 0) {
      throw std::invalid_argument(std::string("actuator ") + kActuatorNames[i] +
                                  " may only have a velocity bias (back-EMF)");
    }
    const mjtNum* range = model.actuator_ctrlrange + 2 * actuator;
    if (range[0] != -range[1] || range[1] <= 0) {
      throw std::invalid_argument(std::string("actuator ") + kActuatorNames[i] +
                                  " needs a symmetric ctrlrange");
    }
    MotorParameters& motor = p.motors[i];
    motor.gear = model.actuator_gear[6 * actuator];  // 6 gear entries per actuator
    motor.torque_per_volt = model.actuator_gainprm[mjNGAIN * actuator];
    motor.emf_damping = -bias[2];
    motor.armature = model.dof_armature[i];
    motor.damping = model.dof_damping[i];
    motor.frictionloss = model.dof_frictionloss[i];
    motor.voltage_limit = range[1];
    parent_body = body;
  }
  const int payload = Id(model, mjOBJ_BODY, kPayloadBody);
  if (model.body_parentid[payload] != parent_body || model.body_jntnum[payload] != 0) {
    throw std::invalid_argument("the payload body must be fixed to the last link");
  }
  p.payload.pos = Vec(model.body_pos + 3 * payload);
  p.payload.radius = model.geom_size[3 * Id(model, mjOBJ_GEOM, kPayloadGeom)];
  // The MJCF carries a negligible placeholder; the scenario decides the real payload.
  p.payload.mass = model.body_mass[payload] > 1e-3 ? model.body_mass[payload] : 0.0;
  return p;
}

void SetPayloadMass(mjModel& model, double mass) {
  const int body = Id(model, mjOBJ_BODY, kPayloadBody);
  const int geom = Id(model, mjOBJ_GEOM, kPayloadGeom);
  const double radius = model.geom_size[3 * geom];
  model.body_mass[body] = mass;
  const double inertia = 0.4 * mass * radius * radius;
  for (int k = 0; k < 3; ++k) {
    model.body_inertia[3 * body + k] = inertia;
    model.body_ipos[3 * body + k] = 0;
  }
  model.body_iquat[4 * body] = 1;
  for (int k = 1; k < 4; ++k) model.body_iquat[4 * body + k] = 0;
  model.geom_rgba[4 * geom + 3] = mass > 0 ? 1.0f : 0.0f;
  // Derived constants (subtree masses, dof_invweight0 that scales the friction constraint's
  // regularisation) depend on the masses.
  DataPtr scratch = MakeData(model);
  mj_setConst(&model, scratch.get());
}

}  // namespace eodbench
