#include "bench/plant/mujoco_model.h"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bench/io/files.h"
#include "bench/io/input_error.h"

namespace eodbench {
namespace {

int Id(const mjModel& model, mjtObj type, const char* name) {
  const int id = mj_name2id(&model, type, name);
  if (id < 0)
    throw std::invalid_argument(std::string("the model has no element named '") + name + "'");
  return id;
}

Eigen::Vector3d Vec(const mjtNum* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Eigen::Quaterniond Quat(const mjtNum* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }

void IgnoreWarning(const char*) {}

[[noreturn]] void ThrowMujocoError(const char* message) {
  throw MujocoError(message != nullptr && message[0] != '\0' ? message : "unknown error");
}

// MuJoCo's messages span lines ("XML parse error 3:\nError=...\n"): one line, "; " between.
std::string OneLine(const std::string& text) {
  std::string out;
  bool gap = false;
  for (const char c : text) {
    if (c == '\n' || c == '\r') {
      gap = true;
      continue;
    }
    if (gap && !out.empty()) out += out.back() == ':' ? " " : "; ";
    gap = false;
    out += c;
  }
  return out;
}

// The values of the attributes of an MJCF text that name files: <include file>, <mesh file>,
// <hfield file>, <skin file>, <texture file fileright ... fileback> (every attribute whose
// name starts with "file"), and <compiler meshdir texturedir>. A scan, not a parse: it may
// see a name inside a comment too, which only means one more file is checked.
void ScanFileAttributes(std::string_view text, std::vector<std::string>* files,
                        std::vector<std::string>* folders, std::vector<std::string>* includes) {
  for (size_t eq = text.find('='); eq != std::string_view::npos; eq = text.find('=', eq + 1)) {
    size_t end = eq;
    while (end > 0 && (text[end - 1] == ' ' || text[end - 1] == '\t' || text[end - 1] == '\n'))
      --end;
    size_t begin = end;
    while (begin > 0 &&
           (std::isalnum(static_cast<unsigned char>(text[begin - 1])) || text[begin - 1] == '_')) {
      --begin;
    }
    const std::string_view name = text.substr(begin, end - begin);
    const bool file = name.rfind("file", 0) == 0;
    const bool folder = name == "meshdir" || name == "texturedir";
    if (!file && !folder) continue;
    size_t quote = eq + 1;
    while (quote < text.size() &&
           (text[quote] == ' ' || text[quote] == '\t' || text[quote] == '\n'))
      ++quote;
    if (quote >= text.size() || (text[quote] != '"' && text[quote] != '\'')) continue;
    const size_t close = text.find(text[quote], quote + 1);
    if (close == std::string_view::npos) continue;
    const std::string value(text.substr(quote + 1, close - quote - 1));
    if (value.empty()) continue;
    if (folder) {
      folders->push_back(value);
    } else {
      files->push_back(value);
      // Only <include> pulls in more MJCF; which element an attribute belongs to is the
      // nearest '<' before it.
      const size_t open = text.rfind('<', begin);
      if (open != std::string_view::npos && text.substr(open + 1, 7) == "include") {
        includes->push_back(value);
      }
    }
  }
}

}  // namespace

std::vector<std::filesystem::path> ModelFiles(const std::filesystem::path& model) {
  namespace fs = std::filesystem;
  const fs::path folder = model.parent_path();
  std::vector<std::string> files, folders, includes;
  std::vector<fs::path> found = {model};
  std::vector<fs::path> pending = {model};
  std::vector<fs::path> scanned;
  size_t checked = 0;
  while (!pending.empty() && scanned.size() < 100) {
    const fs::path mjcf = pending.back();
    pending.pop_back();
    if (std::find(scanned.begin(), scanned.end(), mjcf) != scanned.end()) continue;
    scanned.push_back(mjcf);
    includes.clear();
    ScanFileAttributes(ReadTextFile(mjcf), &files, &folders, &includes);
    for (; checked < files.size(); ++checked) {
      const std::string& file = files[checked];
      std::vector<fs::path> candidates;
      if (fs::path(file).is_absolute()) {
        candidates.push_back(file);
      } else {
        candidates.push_back(folder / file);
        for (const std::string& sub : folders) candidates.push_back(folder / sub / file);
      }
      for (const fs::path& candidate : candidates) {
        struct stat st {};
        if (::stat(candidate.c_str(), &st) != 0) continue;
        Translate<InputError>({model.string(), "file \"" + file + "\"", ""},
                              [&] { CheckInputFile(candidate, kMaxInputBytes, "file"); });
        const fs::path normal = candidate.lexically_normal();
        if (std::find(found.begin(), found.end(), normal) == found.end()) found.push_back(normal);
      }
    }
    // MuJoCo 2.2 resolves <include> against the model's folder.
    for (const std::string& include : includes) {
      const fs::path path = fs::path(include).is_absolute() ? fs::path(include) : folder / include;
      if (IdentifyFile(path)) pending.push_back(path);
    }
  }
  return found;
}

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = IgnoreWarning;
    mju_user_error = ThrowMujocoError;
  });
}

ModelPtr LoadModel(const std::filesystem::path& path) {
  InstallMujocoHandlers();
  CheckInputFile(path, kMaxInputBytes, "model file");
  (void)ModelFiles(path);  // checks each file before MuJoCo opens it
  char error[1000] = "";
  mjModel* raw = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (raw == nullptr) {
    throw InputError(path.string(), "", "MuJoCo could not compile it: " + OneLine(error));
  }
  ModelPtr model(raw, mj_deleteModel);
  Translate<std::invalid_argument>({path.string(), "", "not an EOD-3 model: "},
                                   [&] { ReadPlantParameters(*model); });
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
                                  "actuator on joint " +
                                  kJointNames[i]);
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
