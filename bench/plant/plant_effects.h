#ifndef EODBENCH_BENCH_PLANT_PLANT_EFFECTS_H_
#define EODBENCH_BENCH_PLANT_PLANT_EFFECTS_H_

#include <optional>
#include <vector>

#include "controllers/common/types.h"

namespace eodbench {

// A torque pulse at one joint: an external knock on the link about the joint's axis,
// reacted by the parent body, applied at every physics step k with t <= k dt < t + duration.
struct TorquePulse {
  int joint = 0;          // 0, 1, 2 for q1, q2, q3 (the scenario file says 1, 2, 3)
  double t = 0.0;         // s
  double duration = 0.0;  // s
  double torque = 0.0;    // N m, positive along the joint's axis
};

// How the true arm differs from the MJCF that the controllers' nominal model comes from.
// Every member's default is "off": a default PlantEffects gives today's ideal plant, bit for
// bit. The physics of each is in models/README.md; each member's scenario key, unit, ranges
// and off value are in the effect table, effect_table.h (which also lists the members outside
// it). Per-joint values are indexed q1, q2, q3.
struct PlantEffects {
  Vec3 worm_efficiency = Vec3::Ones();      // –, forward efficiency eta of the worm gearbox
  std::optional<Vec3> drag_nm;              // N m, Coulomb drag; absent: the MJCF's frictionloss
  Vec3 backlash_deg = Vec3::Zero();         // deg, total play between gearbox output and link
  Vec3 deadband_v = Vec3::Zero();           // V, |u| below it gives 0 V at the motor
  std::optional<Vec3> supply_v;             // V, the motor gets clamp(u, +-supply)
  Vec3 mass_scale = Vec3::Ones();           // –, link masses and inertias
  Vec3 kt_scale = Vec3::Ones();             // –, torque constant K_t (= K_e)
  Vec3 resistance_scale = Vec3::Ones();     // –, winding resistance R
  Vec3 rotor_inertia_scale = Vec3::Ones();  // –, rotor inertia J_m (the joint's armature)
  Vec3 damping_scale = Vec3::Ones();        // –, viscous friction B_m (the joint's damping)
  std::vector<TorquePulse> disturbances;
  std::optional<double> payload_attach_at;  // s; absent: the payload is there from t = 0

  bool HasBacklash() const { return (backlash_deg.array() > 0.0).any(); }
  bool HasWormGear() const { return (worm_efficiency.array() < 1.0).any(); }
};

}  // namespace eodbench

#endif  // EODBENCH_BENCH_PLANT_PLANT_EFFECTS_H_
