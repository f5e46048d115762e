#include "controllers/registry.h"

#include <vector>

#include "controllers/abftsmc/abftsmc.h"
#include "controllers/computed_torque/computed_torque.h"
#include "controllers/pid/pid.h"
#include "controllers/rcsmc/rcsmc.h"

namespace eodbench {
namespace {

// The factory for controller type T, for ControlLawEntry::make.
template <typename T>
std::unique_ptr<Controller> Make(const ParameterList& parameters,
                                 const ControllerContext& context) {
  return std::make_unique<T>(parameters, context);
}

}  // namespace

std::span<const ControlLawEntry> ControlLaws() {
  // Listed explicitly, in report order; no static-registration tricks.
  // `tuned`: what `eodbench tune` searches (one value for all three joints), everything
  // else stays at its documented default. ABFTSMC keeps Table 3 and tunes only w.
  static const std::vector<ControlLawEntry> kLaws = {
      {"pid", "independent PID per joint with anti-windup and filtered derivative (baseline)",
       PidDefaults, Make<PidController>,
       {{"kp", 10.0, 3000.0, true, 300.0}, {"ki", 1.0, 1e4, true, 600.0}, {"kd", 0.05, 100.0, true, 5.0}}},
      {"rcsmc", "continuous terminal sliding mode + extended state observer, ref. [34]",
       RcsmcDefaults, Make<RcsmcController>,
       {{"c", 1.0, 100.0, true, 10.0},
        {"k1", 0.5, 200.0, true, 10.0},
        {"k2", 0.05, 100.0, true, 2.0},
        {"observer_bandwidth", 5.0, 300.0, true, 40.0}}},
      {"abftsmc", "adaptive backstepping fast-terminal sliding mode, eqs. (14)-(32)",
       AbftsmcDefaults, Make<AbftsmcController>, {{"learning_rate", 0.1, 1e4, true, 20.0}}},
      // The worked example of controllers/README.md, not one of the paper's controllers.
      {"ctpd", "computed-torque PD on the nominal model (README example)",
       ComputedTorqueDefaults, Make<ComputedTorqueController>,
       {{"kp", 10.0, 5000.0, true, 400.0}, {"kd", 1.0, 200.0, true, 40.0}}},
  };
  return kLaws;
}

const ControlLawEntry* FindControlLaw(std::string_view name) {
  for (const ControlLawEntry& entry : ControlLaws()) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

}  // namespace eodbench
