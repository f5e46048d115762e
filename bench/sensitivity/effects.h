#ifndef EODBENCH_BENCH_SENSITIVITY_EFFECTS_H_
#define EODBENCH_BENCH_SENSITIVITY_EFFECTS_H_

// The real arm's imperfections that the sensitivity study moves one at a time
// (bench/sensitivity/README.md) are the effect table's, bench/plant/effect_table.h: each with
// the value that means "off" (the ideal plant), its legal range and its prior range, whose two
// ends are the study's default levels.

#include "bench/plant/effect_table.h"
#include "bench/scenario/scenario.h"

namespace eodbench {

// The scenario with every effect of the table off: the ideal plant (the MJCF's drag, the ideal
// gear, motor and links) and no sensing latency. The payload, its attach time, the torque
// pulses and the other sensor settings stay: they are what the scenario asks of the arm, not
// imperfections of it.
Scenario StripEffects(Scenario scenario);

// `stripped` (StripEffects') with `effect` at `value` on every joint; `value` must be a legal
// level (CheckLevel).
Scenario WithEffect(Scenario stripped, Effect effect, double value);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_SENSITIVITY_EFFECTS_H_
