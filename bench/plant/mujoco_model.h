#ifndef EODBENCH_BENCH_PLANT_MUJOCO_MODEL_H_
#define EODBENCH_BENCH_PLANT_MUJOCO_MODEL_H_

#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <vector>

#include "controllers/common/plant_parameters.h"

namespace eodbench {

// Owning handles for MuJoCo's C objects: nothing in eodbench calls mj_delete* by hand.
using ModelPtr = std::unique_ptr<mjModel, decltype(&mj_deleteModel)>;
using DataPtr = std::unique_ptr<mjData, decltype(&mj_deleteData)>;

// Compiles an MJCF file. Throws InputError naming the file and MuJoCo's own message (on one
// line). Before MuJoCo opens anything, the file and every file it names (<include>, meshes,
// height fields, textures, skins) that exists must be a regular file of at most
// kMaxInputBytes (bench/io/files.h): a FIFO would block MuJoCo's open. Also checks that it is
// an EOD-3-shaped model (see ReadPlantParameters).
ModelPtr LoadModel(const std::filesystem::path& path);

// Every file a model reads, each once, in the order found: the MJCF itself, then every file it
// (or an MJCF it includes) names that exists where MuJoCo 2.2 would look for it: beside the
// model, or under <compiler meshdir/texturedir> (<include>, meshes, height fields, textures,
// skins). Each must be a regular file of at most kMaxInputBytes (InputError otherwise); one
// that does not exist is left out, for MuJoCo's own message. A campaign's identity and a
// result's provenance hash these (bench/runner/provenance.h).
std::vector<std::filesystem::path> ModelFiles(const std::filesystem::path& model);

// A deep copy, so one run can set its payload without touching anyone else's model.
ModelPtr CopyModel(const mjModel& model);
DataPtr MakeData(const mjModel& model);

// The names the rest of the suite relies on.
inline constexpr const char* kJointNames[] = {"q1", "q2", "q3"};
inline constexpr const char* kActuatorNames[] = {"m1", "m2", "m3"};
inline constexpr const char* kPayloadBody = "payload";
inline constexpr const char* kPayloadGeom = "payload_geom";
inline constexpr const char* kEndEffectorSite = "ee";

// Fills the nominal model's parameters from the compiled model: the single source of truth
// for links, motors and the payload is the MJCF. Throws std::invalid_argument if the model
// does not have the expected structure (three hinge joints q1..q3 in a chain, one
// <general> affine actuator per joint, a payload body fixed to the last link).
PlantParameters ReadPlantParameters(const mjModel& model);

// Sets the payload body to a solid sphere of `mass` kg (its radius from the payload geom),
// hides its geom when the mass is 0, and recomputes MuJoCo's derived constants.
void SetPayloadMass(mjModel& model, double mass);

// A fatal MuJoCo error at run time (mju_error: its stack overflowed, an allocation failed),
// thrown from the handler InstallMujocoHandlers() installs. what() is MuJoCo's message.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs MuJoCo's user handlers once per process:
// - mju_user_warning ignores the message: eodbench reads mjData's warning counters instead
//   and reports them in its own outputs (a warning that invalidates a step ends the run as
//   diverged), and nothing is printed or written to MUJOCO_LOG.TXT;
// - mju_user_error throws MujocoError. MuJoCo 2.2.2's default prints "Press Enter to exit",
//   waits on stdin, appends to MUJOCO_LOG.TXT in the working folder and exits with status 1;
//   a handler that returns would let MuJoCo carry on past the error. The exception unwinds
//   through MuJoCo's C frames, which is sound here: Debian builds libmujoco with GCC's default
//   -fasynchronous-unwind-tables (its 303 exported functions all have unwind entries, 1247 in
//   all; C frames have no destructors to run), MuJoCo 2.2's engine takes no locks and keeps a
//   step's scratch memory on the mjData's own stack, and that mjData, left inconsistent, is
//   destroyed with the unwinding Plant and never reused. Tested with a model that overflows
//   MuJoCo's stack at run time (tests/cli/data/stack_overflow.xml), under ASan too. MuJoCo's
//   compiler installs its own thread-local handler (setjmp/longjmp) while compiling, so compile
//   errors still come back as mj_loadXML's text.
void InstallMujocoHandlers();

}  // namespace eodbench

#endif  // EODBENCH_BENCH_PLANT_MUJOCO_MODEL_H_
