#ifndef EODBENCH_BENCH_PLANT_PLANT_MODEL_H_
#define EODBENCH_BENCH_PLANT_PLANT_MODEL_H_

#include <array>
#include <filesystem>

#include "bench/plant/mujoco_model.h"
#include "bench/plant/plant_effects.h"
#include "controllers/common/types.h"

namespace eodbench {

// Name of the motor-side hinge that BuildBacklashModel adds for joint i: "q1_motor", ...
inline constexpr const char* kMotorJointNames[] = {"q1_motor", "q2_motor", "q3_motor"};

// Where each joint of the arm lives in a plant model.
//   rigid (the MJCF as it is): one hinge per joint, motor and link turn together,
//     motor_dof = link_dof.
//   with backlash (BuildBacklashModel): two coincident hinges per joint in the link's body,
//     qi_motor (gearbox output: actuator, armature, damping, friction) and qi (the play,
//     limited to +-play/2); the link's angle is q_motor + q_play.
struct JointLayout {
  int motor_dof = 0;   // dof (and qvel index) the actuator drives
  int link_dof = 0;    // dof of the hinge the link body turns on last
  int motor_qpos = 0;  // qpos index of motor_dof
  int link_qpos = 0;   // qpos index of link_dof
  int actuator = 0;
  int body = 0;            // the link's body
  double half_play = 0.0;  // rad, 0 when rigid

  bool split() const { return motor_dof != link_dof; }
};

using PlantLayout = std::array<JointLayout, kJoints>;

// Reads the layout of an EOD-3 plant model, rigid or with backlash. Throws
// std::invalid_argument if the joints, actuators or hinges are not where they should be.
PlantLayout ReadPlantLayout(const mjModel& model);

// Compiles the MJCF at `mjcf` with backlash: for every joint with play_rad[i] > 0, a copy of
// the hinge named qi_motor is inserted just before qi (same axis and position, and whatever
// armature, damping and friction qi had); the actuator on qi is moved to qi_motor; and qi
// keeps no armature, damping or friction and is limited to +-play/2 with a stiff, critically
// damped limit. The edited XML is compiled from memory (mjVFS) under the original's name, so
// paths inside it resolve as before. Joints with no play stay single hinges. The joints and
// the actuators must be in the main file, not in an <include>d one.
// Throws InputError naming the file if it cannot be read, edited or compiled.
ModelPtr BuildBacklashModel(const std::filesystem::path& mjcf, const Vec3& play_rad);

// Which joints have play: the shape of a backlash model (its hinges, dofs and actuators).
using BacklashShape = std::array<bool, kJoints>;
BacklashShape ShapeOf(const Vec3& play_rad);  // play_rad[i] > 0

// BuildBacklashModel compiled once per shape, for callers that need many plays (a campaign
// draws one per run): Make(play_rad) copies the compiled model and sets each play hinge's
// jnt_range to what compiling the MJCF with that play would give, bit for bit (the play
// enters the compiled model nowhere else; tests/bench/backlash_test.cc compares whole
// models). Immutable after construction: Make is safe from several threads.
class BacklashTemplate {
 public:
  // Throws as BuildBacklashModel does.
  BacklashTemplate(const std::filesystem::path& mjcf, const BacklashShape& shape);

  // Throws std::invalid_argument if ShapeOf(play_rad) is not this template's shape.
  ModelPtr Make(const Vec3& play_rad) const;

  const BacklashShape& shape() const { return shape_; }

 private:
  ModelPtr model_{nullptr, mj_deleteModel};
  BacklashShape shape_{};
  PlantLayout layout_{};
  double angle_unit_ = 1.0;  // MJCF angle units per radian: 180/pi, or 1 with angle="radian"
};

// Applies the mismatch settings of `effects` to the plant's own copy of the model, each only
// where it differs from 1 (or is given): link i's body mass and inertia times mass_scale;
// the actuator's gain K_t/R times kt/R_scale and its back-EMF term -K_t K_e/R times
// kt^2/R_scale (K_e = K_t in SI units); armature times rotor_inertia_scale; damping times
// damping_scale; frictionloss = drag_nm. All on the motor-side dof. The caller then calls
// mj_setConst (SetPayloadMass does) so that MuJoCo's derived constants follow.
void ApplyMismatch(mjModel& model, const PlantLayout& layout, const PlantEffects& effects);

// Makes a backlash model as cheap to step as the rigid one: MuJoCo's implicit integrator
// differentiates the Coriolis forces at every step, which costs four times more at six dofs
// than at three. This switches to MuJoCo's Euler integrator, which is implicit in joint
// damping, and moves each motor's back-EMF term (-N^2 K_t K_e / R q', a pure viscous torque)
// from the actuator's bias into the motor hinge's damping. The equations are the same; only
// the implicit treatment of the (small) Coriolis terms is dropped, which changes an exp2-long
// open-loop run of the rigid model by about 1e-5 deg (tests/bench/backlash_test.cc).
// Call after ApplyMismatch.
void UseEulerWithEmfDamping(mjModel& model, const PlantLayout& layout);

// The limit's solref (time constant s, damping ratio) and solimp of the play hinges.
inline constexpr const char* kPlaySolref = "0.002 1";
inline constexpr const char* kPlaySolimp = "0.99 0.999 0.0001";

}  // namespace eodbench

#endif  // EODBENCH_BENCH_PLANT_PLANT_MODEL_H_
