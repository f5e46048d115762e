#ifndef EODBENCH_BENCH_PLANT_EFFECT_TABLE_H_
#define EODBENCH_BENCH_PLANT_EFFECT_TABLE_H_

// The real arm's effects, each described once: its scenario key, its unit, the range a
// scenario may give it (legal), the range the real arm plausibly has (prior: models/README.md
// gives each range's source), the range physics allows (physical: what the identification
// searches), the value that means "off", and the setting it writes. The
// scenario reader, the sensitivity study, the identification, `eodbench --list-effects` and
// the docs' tables take the effects from here; none spells a key or a range again.
//
// Ten are members of PlantEffects (the `plant` object of a scenario); one, the latency of the
// sensing chain, is SensorConfig::latency_samples (`sensors.latency_samples`): models/README.md
// counts it among the real arm's effects and the study and the fit vary it with the others.
//
// Outside the table, because they are not one number in a fixed range:
//   - PlantEffects::disturbances: a list of torque pulses (joint, time, duration, torque)
//     whose times are bounded by the scenario's duration;
//   - PlantEffects::payload_attach_at: a time, bounded by the scenario's duration.
// Both are what a scenario asks of the arm (knocks, a grab), not imperfections of it: the
// study keeps them when it strips the effects. The sensors' other settings (mode, encoder
// bits, filter, noise) configure the sensing chain and are read by the scenario reader.
//
// A new effect: its member in PlantEffects (or SensorConfig), an Effect and a row of the table
// (effect_table.cc), and its physics (plant.cc or plant_model.cc). The scenario reader, the
// sensitivity study and --list-effects take it from the row; the tests below then name the doc
// tables and the schema entry it still needs.
//
// Copies for readers outside the program (scenarios/scenario.schema.json, the docs' tables of
// the effects, campaigns/real-arm.json) are checked against this table by
// tests/bench/effect_table_test.cc and tests/bench/scenario_schema_test.cc.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "bench/plant/plant_effects.h"
#include "bench/sensors/sensor_model.h"
#include "controllers/common/types.h"

namespace eodbench {

// In the table's order, which is the order of reports and of --list-effects.
enum class Effect {
  kWormEfficiency,
  kDragNm,
  kBacklashDeg,
  kDeadbandV,
  kSupplyV,
  kMassScale,
  kKtScale,
  kResistanceScale,
  kRotorInertiaScale,
  kDampingScale,
  kLatencySamples,
};
inline constexpr int kEffectCount = static_cast<int>(Effect::kLatencySamples) + 1;

// Where an effect's key lives in a scenario file: `plant.<key>` or `sensors.<key>`.
enum class EffectSection { kPlant, kSensors };
std::string_view EffectSectionKey(EffectSection section);  // "plant", "sensors"

struct EffectRange {
  double min = 0.0;
  double max = 0.0;
  bool Contains(double value) const { return value >= min && value <= max; }  // false for NaN
};

// The setting an effect writes: a per-joint member of PlantEffects that is always there, one
// that may be absent (absent: off), or a whole number of the sensing chain.
using EffectField =
    std::variant<Vec3 PlantEffects::*, std::optional<Vec3> PlantEffects::*, int SensorConfig::*>;

struct EffectEntry {
  Effect effect;
  std::string_view key;  // the scenario key inside `section`, e.g. "backlash_deg"
  EffectSection section;
  std::string_view unit;  // "" for a ratio
  EffectRange legal;      // what a scenario may give it
  EffectRange prior;      // plausible on the real arm before any data; inside `legal`
  EffectRange physical;   // what physics allows (the identification's bounds); holds `prior`
  // The ideal arm's value. For a field that may be absent, off is absent and this is what
  // absence amounts to on models/eod3.xml (its frictionloss, the controllers' 12 V).
  double off;
  EffectField field;
  std::string_view meaning;  // a few words, for reports and --list-effects

  bool whole() const { return std::holds_alternative<int SensorConfig::*>(field); }
  // Per joint: a scenario gives one number for every joint or [q1, q2, q3].
  bool per_joint() const { return !whole(); }
  bool optional() const {
    return std::holds_alternative<std::optional<Vec3> PlantEffects::*>(field);
  }
  std::string Path() const;     // "plant.backlash_deg": the key as messages and docs name it
  std::string Pointer() const;  // "/plant/backlash_deg": a JSON pointer into a scenario
};

// Every effect, in Effect's order.
std::span<const EffectEntry> Effects();
const EffectEntry& EffectInfo(Effect effect);

// The effect whose key is `key` (without its section), or nullptr.
const EffectEntry* FindEffect(std::string_view key);
// The same; InputError naming `file` and `field` and listing the keys if there is none.
const EffectEntry& EffectOrThrow(std::string_view key, const std::string& file,
                                 const std::string& field);
// Every key, in order, joined by ", " (for messages and --help).
std::string EffectKeys();

// InputError naming `file` and `field`, with the legal range, unless `value` is a legal level
// of `effect` (finite, in the legal range, whole for a whole-number effect).
void CheckLevel(Effect effect, double value, const std::string& file, const std::string& field);

// The effect's setting: per joint, the whole-number one on every joint; nullopt if absent.
std::optional<Vec3> EffectValue(Effect effect, const PlantEffects& plant,
                                const SensorConfig& sensors);

// Writes `value` as the effect's setting, on every joint for a per-joint one. `value` must be
// a legal level (CheckLevel); std::logic_error otherwise (a bug in the caller).
void SetEffect(Effect effect, double value, PlantEffects& plant, SensorConfig& sensors);
// Writes one value per joint, as read (the scenario reader checks each against the legal
// range); std::logic_error for an effect that is not per joint.
void SetEffect(Effect effect, const Vec3& value, PlantEffects& plant);
// Turns the effect off: its off value, or absent.
void SetOff(Effect effect, PlantEffects& plant, SensorConfig& sensors);
// Turns every effect of the table off; disturbances, payload_attach_at and the other sensor
// settings stay.
void SetAllOff(PlantEffects& plant, SensorConfig& sensors);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_PLANT_EFFECT_TABLE_H_
