#ifndef EODBENCH_BENCH_PLANT_MUJOCO_MODEL_H_
#define EODBENCH_BENCH_PLANT_MUJOCO_MODEL_H_

#include <filesystem>
#include <memory>

#include <mujoco/mujoco.h>

#include "controllers/common/plant_parameters.h"

namespace eodbench {

// Owning handles for MuJoCo's C objects: nothing in eodbench calls mj_delete* by hand.
using ModelPtr = std::unique_ptr<mjModel, decltype(&mj_deleteModel)>;
using DataPtr = std::unique_ptr<mjData, decltype(&mj_deleteData)>;

// Compiles an MJCF file. Throws InputError naming the file and MuJoCo's own message.
// Also checks that it is an EOD-3-shaped model (see ReadPlantParameters).
ModelPtr LoadModel(const std::filesystem::path& path);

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

// Silences MuJoCo's console/log-file warnings once per process: eodbench reads mjData's
// warning counters instead and reports them in its own outputs.
void InstallMujocoHandlers();

}  // namespace eodbench

#endif  // EODBENCH_BENCH_PLANT_MUJOCO_MODEL_H_
