#include "bench/sensitivity/effects.h"

namespace eodbench {

Scenario StripEffects(Scenario scenario) {
  SetAllOff(scenario.plant, scenario.sensors);
  return scenario;
}

Scenario WithEffect(Scenario stripped, Effect effect, double value) {
  SetEffect(effect, value, stripped.plant, stripped.sensors);
  return stripped;
}

}  // namespace eodbench
