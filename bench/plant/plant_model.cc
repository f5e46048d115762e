#include "bench/plant/plant_model.h"

#include <tinyxml2.h>

#include <cstring>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

#include "bench/io/format.h"
#include "bench/io/input_error.h"

namespace eodbench {
namespace {

using tinyxml2::XMLElement;

int NamedId(const mjModel& model, mjtObj type, const char* name) {
  return mj_name2id(&model, type, name);
}

// The first element named `tag` with name="`name`" in the subtree of `root`, depth first.
XMLElement* FindNamed(XMLElement* root, const char* tag, const std::string& name) {
  for (XMLElement* e = root->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const char* n = e->Attribute("name");
    if (std::strcmp(e->Name(), tag) == 0 && n != nullptr && name == n) return e;
    if (XMLElement* found = FindNamed(e, tag, name)) return found;
  }
  return nullptr;
}

// MJCF angles are in degrees unless <compiler angle="radian">.
bool AnglesInDegrees(XMLElement* root) {
  bool degrees = true;
  for (XMLElement* c = root->FirstChildElement("compiler"); c != nullptr;
       c = c->NextSiblingElement("compiler")) {
    if (const char* angle = c->Attribute("angle")) degrees = std::strcmp(angle, "radian") != 0;
  }
  return degrees;
}

// Moves every actuator on joint `from` to joint `to`; returns how many there were.
int RetargetActuators(XMLElement* root, const std::string& from, const std::string& to) {
  int moved = 0;
  for (XMLElement* section = root->FirstChildElement("actuator"); section != nullptr;
       section = section->NextSiblingElement("actuator")) {
    for (XMLElement* a = section->FirstChildElement(); a != nullptr; a = a->NextSiblingElement()) {
      const char* joint = a->Attribute("joint");
      if (joint != nullptr && from == joint) {
        a->SetAttribute("joint", to.c_str());
        ++moved;
      }
    }
  }
  return moved;
}

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

}  // namespace

PlantLayout ReadPlantLayout(const mjModel& model) {
  PlantLayout layout;
  for (int i = 0; i < kJoints; ++i) {
    JointLayout& j = layout[i];
    const int link = NamedId(model, mjOBJ_JOINT, kJointNames[i]);
    const int actuator = NamedId(model, mjOBJ_ACTUATOR, kActuatorNames[i]);
    if (link < 0 || actuator < 0) {
      throw std::invalid_argument(std::string("the plant model has no joint ") + kJointNames[i] +
                                  " or no actuator " + kActuatorNames[i]);
    }
    const int motor_named = NamedId(model, mjOBJ_JOINT, kMotorJointNames[i]);
    const int motor = motor_named >= 0 ? motor_named : link;
    if (model.jnt_type[link] != mjJNT_HINGE || model.jnt_type[motor] != mjJNT_HINGE ||
        model.jnt_bodyid[link] != model.jnt_bodyid[motor]) {
      throw std::invalid_argument(std::string("joint ") + kJointNames[i] +
                                  ": the motor and link hinges must be hinges of one body");
    }
    if (model.actuator_trntype[actuator] != mjTRN_JOINT ||
        model.actuator_trnid[2 * actuator] != motor) {
      throw std::invalid_argument(std::string("actuator ") + kActuatorNames[i] +
                                  " must drive the motor-side hinge of " + kJointNames[i]);
    }
    j.motor_dof = model.jnt_dofadr[motor];
    j.link_dof = model.jnt_dofadr[link];
    j.motor_qpos = model.jnt_qposadr[motor];
    j.link_qpos = model.jnt_qposadr[link];
    j.actuator = actuator;
    j.body = model.jnt_bodyid[link];
    if (j.split()) {
      if (!model.jnt_limited[link] || model.jnt_range[2 * link] != -model.jnt_range[2 * link + 1]) {
        throw std::invalid_argument(std::string("the play hinge ") + kJointNames[i] +
                                    " must be limited symmetrically");
      }
      j.half_play = model.jnt_range[2 * link + 1];
    }
  }
  return layout;
}

void ApplyMismatch(mjModel& model, const PlantLayout& layout, const PlantEffects& effects) {
  for (int i = 0; i < kJoints; ++i) {
    const JointLayout& j = layout[i];
    if (const double s = effects.mass_scale[i]; s != 1.0) {
      model.body_mass[j.body] *= s;
      for (int k = 0; k < 3; ++k) model.body_inertia[3 * j.body + k] *= s;
    }
    const double kt = effects.kt_scale[i], r = effects.resistance_scale[i];
    if (kt != 1.0 || r != 1.0) {
      model.actuator_gainprm[mjNGAIN * j.actuator] *= kt / r;
      model.actuator_biasprm[mjNBIAS * j.actuator + 2] *= kt * kt / r;
    }
    if (const double s = effects.rotor_inertia_scale[i]; s != 1.0) {
      model.dof_armature[j.motor_dof] *= s;
    }
    if (const double s = effects.damping_scale[i]; s != 1.0) model.dof_damping[j.motor_dof] *= s;
    if (effects.drag_nm) model.dof_frictionloss[j.motor_dof] = (*effects.drag_nm)[i];
  }
}

void UseEulerWithEmfDamping(mjModel& model, const PlantLayout& layout) {
  model.opt.integrator = mjINT_EULER;
  for (const JointLayout& j : layout) {
    const double gear = model.actuator_gear[6 * j.actuator];
    mjtNum& emf = model.actuator_biasprm[mjNBIAS * j.actuator + 2];
    model.dof_damping[j.motor_dof] += -emf * gear * gear;
    emf = 0.0;
  }
}

namespace {

// The play hinge's half range as it appears in the edited MJCF, in its angle units.
double HalfPlayInMjcfUnits(double play_rad, double angle_unit) {
  return 0.5 * play_rad * angle_unit;
}

// What MuJoCo's compiler makes of that number: it reads the attribute (written in shortest
// round-trip form, so it reads back exactly) and converts degrees to radians.
double CompiledHalfPlay(double play_rad, double angle_unit) {
  const double half = HalfPlayInMjcfUnits(play_rad, angle_unit);
  return angle_unit == 1.0 ? half : half * (mjPI / 180.0);
}

ModelPtr CompileBacklashModel(const std::filesystem::path& mjcf, const Vec3& play_rad,
                              double* angle_unit_out);

}  // namespace

ModelPtr BuildBacklashModel(const std::filesystem::path& mjcf, const Vec3& play_rad) {
  return CompileBacklashModel(mjcf, play_rad, nullptr);
}

BacklashShape ShapeOf(const Vec3& play_rad) {
  BacklashShape shape{};
  for (int i = 0; i < kJoints; ++i) shape[i] = play_rad[i] > 0.0;
  return shape;
}

BacklashTemplate::BacklashTemplate(const std::filesystem::path& mjcf, const BacklashShape& shape)
    : shape_(shape) {
  Vec3 play = Vec3::Zero();
  for (int i = 0; i < kJoints; ++i) play[i] = shape[i] ? 1e-2 : 0.0;  // any play: reset in Make
  model_ = CompileBacklashModel(mjcf, play, &angle_unit_);
  layout_ = ReadPlantLayout(*model_);
}

ModelPtr BacklashTemplate::Make(const Vec3& play_rad) const {
  if (ShapeOf(play_rad) != shape_) {
    throw std::invalid_argument("BacklashTemplate: the play's joints differ from the template's");
  }
  ModelPtr model = CopyModel(*model_);
  for (int i = 0; i < kJoints; ++i) {
    if (!shape_[i]) continue;
    const int joint = model->dof_jntid[layout_[i].link_dof];
    const double half = CompiledHalfPlay(play_rad[i], angle_unit_);
    model->jnt_range[2 * joint] = -half;
    model->jnt_range[2 * joint + 1] = half;
  }
  return model;
}

namespace {

ModelPtr CompileBacklashModel(const std::filesystem::path& mjcf, const Vec3& play_rad,
                              double* angle_unit_out) {
  InstallMujocoHandlers();
  const std::string file = mjcf.string();
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) {
    throw InputError(file, "", std::string("cannot read the MJCF for backlash: ") + doc.ErrorStr());
  }
  XMLElement* root = doc.RootElement();
  if (root == nullptr || std::strcmp(root->Name(), "mujoco") != 0) {
    throw InputError(file, "", "expected an MJCF file with a <mujoco> root");
  }
  const double angle_unit = AnglesInDegrees(root) ? 180.0 / std::numbers::pi : 1.0;
  if (angle_unit_out != nullptr) *angle_unit_out = angle_unit;
  for (int i = 0; i < kJoints; ++i) {
    if (!(play_rad[i] > 0.0)) continue;
    XMLElement* joint = FindNamed(root, "joint", kJointNames[i]);
    if (joint == nullptr) {
      throw InputError(file, "",
                       std::string("backlash: no <joint name=\"") + kJointNames[i] + "\">");
    }
    // The motor-side hinge: a copy of qi (its axis, position, class and any explicit
    // armature, damping and friction), placed before it in the same body.
    XMLElement* motor = joint->DeepClone(&doc)->ToElement();
    motor->SetAttribute("name", kMotorJointNames[i]);
    XMLElement* body = joint->Parent()->ToElement();
    if (const tinyxml2::XMLNode* before = joint->PreviousSibling()) {
      body->InsertAfterChild(const_cast<tinyxml2::XMLNode*>(before), motor);
    } else {
      body->InsertFirstChild(motor);
    }
    // The link-side hinge: nothing but the play.
    const double half = HalfPlayInMjcfUnits(play_rad[i], angle_unit);
    joint->SetAttribute("armature", "0");
    joint->SetAttribute("damping", "0");
    joint->SetAttribute("frictionloss", "0");
    joint->SetAttribute("stiffness", "0");
    joint->SetAttribute("limited", "true");
    joint->SetAttribute("range", (FormatExact(-half) + " " + FormatExact(half)).c_str());
    joint->SetAttribute("margin", "0");
    joint->SetAttribute("solreflimit", kPlaySolref);
    joint->SetAttribute("solimplimit", kPlaySolimp);
    if (RetargetActuators(root, kJointNames[i], kMotorJointNames[i]) != 1) {
      throw InputError(file, "",
                       std::string("backlash: expected one actuator on joint ") + kJointNames[i]);
    }
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  const int size = printer.CStrSize() - 1;  // without the terminating NUL

  // mjVFS holds 2000 file names of 1000 bytes: far too big for the stack.
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), file.c_str(), size) != 0) {
    throw InputError(file, "", "backlash: could not place the edited MJCF in MuJoCo's VFS");
  }
  const int index = mj_findFileVFS(vfs.get(), file.c_str());
  std::memcpy(vfs->filedata[index], printer.CStr(), static_cast<size_t>(size));
  char error[1000] = "";
  mjModel* raw = mj_loadXML(file.c_str(), vfs.get(), error, sizeof(error));
  if (raw == nullptr) {
    throw InputError(file, "",
                     std::string("backlash: MuJoCo could not compile the edited model: ") + error);
  }
  ModelPtr model(raw, mj_deleteModel);
  Translate<std::invalid_argument>({file, "", "backlash: "}, [&] { ReadPlantLayout(*model); });
  return model;
}

}  // namespace

}  // namespace eodbench
