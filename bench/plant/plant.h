#ifndef EODBENCH_BENCH_PLANT_PLANT_H_
#define EODBENCH_BENCH_PLANT_PLANT_H_

#include <array>
#include <string>
#include <vector>

#include "bench/plant/mujoco_model.h"
#include "bench/plant/plant_effects.h"
#include "bench/plant/plant_model.h"
#include "bench/plant/worm_gear.h"
#include "controllers/common/types.h"

namespace eodbench {

// The simulated arm: its own copy of the model (so the payload and the effects are per run,
// and runs on different threads share nothing) and one mjData. Voltages in, true joint state
// out. The real-arm effects (models/README.md) live here and nowhere else:
//   construction  mismatch scales and drag (ApplyMismatch), the payload
//   Command()     deadband and supply between the clamped command and the motor
//   Step()        torque pulses, the payload appearing, the worm gear's friction
// and, with backlash, `model` must be BuildBacklashModel's (q() is then the link's angle).
// With a default PlantEffects none of this runs: the plant is the ideal one, bit for bit.
class Plant {
 public:
  // Copies `model` (the MJCF as compiled, or BuildBacklashModel's when effects have backlash),
  // applies the effects' mismatch, sets the payload to `payload_mass` kg (from
  // effects.payload_attach_at on, if given) and the physics step to `timestep` s (the
  // scenario's, which overrides the MJCF's).
  // @throws std::invalid_argument if `model` does not have the layout `effects` needs.
  Plant(const mjModel& model, double payload_mass, double timestep,
        const PlantEffects& effects = {});

  // At rest at link angles q0 (rad), t = 0, all warning counters cleared. With backlash each
  // link starts on the flank that gravity presses it against (in the middle of the play if
  // gravity has no torque about its joint), so that its angle is exactly q0.
  void Reset(const Vec3& q0);

  // Sets the command u (V), held from now on (zero-order hold). It is clamped to the
  // actuators' ctrlrange here, the one place the voltage is clamped; returns the clamped
  // voltage, which is what the controller is told. The motor then gets MotorVoltage(): 0 where
  // |clamped| < deadband, then clamped to +-supply.
  Vec3 Command(const Vec3& u);

  // Advances the physics by one timestep under the command held. Allocates nothing.
  void Step();

  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }
  Vec3 q() const;             // rad, true link angles (what the encoders read)
  Vec3 qdot() const;          // rad/s, true link rates
  Vec3 GearboxAngle() const;  // rad, the gearbox output; q() - GearboxAngle() is the play taken
  Vec3 MotorVoltage() const;  // V, at the motor terminals, as held now
  Vec3 VoltageLimit() const;

  // Empty while the simulation is healthy; otherwise why it is not (a non-finite state, or a
  // MuJoCo warning that invalidates the step, such as a bad acceleration).
  std::string FailureReason() const;

  const mjModel& model() const { return *model_; }
  const mjData& data() const { return *data_; }
  mjModel& mutable_model() { return *model_; }
  const PlantLayout& layout() const { return layout_; }

 private:
  struct Pulse {
    long long first_step, end_step;  // active for first_step <= step < end_step
    int joint;
    double torque;  // N m
  };

  void ApplyPulses();
  void UpdateWormFriction();

  ModelPtr model_;          // the model being simulated
  ModelPtr payload_model_;  // with payload_attach_at: the same with the payload, swapped in
  DataPtr data_;
  PlantLayout layout_;
  long long step_ = 0;  // physics steps since Reset; time = step_ * timestep
  long long attach_step_ = -1;
  bool attached_ = false;
  Vec3 deadband_ = Vec3::Zero();
  Vec3 supply_ = Vec3::Zero();
  bool has_supply_ = false;
  std::vector<Pulse> pulses_;
  std::array<WormGear, kJoints> worm_{};
  bool has_worm_ = false;
  std::vector<mjtNum> mass_matrix_;  // nv x nv scratch for the worm gear
};

// The first physics step k with k dt >= t (times within 1e-9 dt of a step count as on it).
long long FirstStepAtOrAfter(double t, double timestep);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_PLANT_PLANT_H_
