#include "bench/plant/effect_table.h"

#include <array>
#include <cmath>
#include <stdexcept>

#include "bench/io/format.h"
#include "bench/io/input_error.h"

namespace eodbench {
namespace {

// Legal: what a scenario accepts, wide enough for any arm of this kind. Prior: the real arm
// as one would guess it before any data (models/README.md, "The real arm: effects on top of the
// reference plant", gives the source of each); the sensitivity study moves each effect to both
// ends of it, and campaigns/real-arm-prior draws from it. Physical: what physics allows on an
// arm of this kind, the identification's search bounds (bench/identify/README.md); for an
// effect that is not fitted it is the prior.
constexpr EffectRange kScaleLegal = {0.5, 2.0};  // –, mass, K_t, R, J_m, B_m

constexpr std::array<EffectEntry, kEffectCount> kTable = {{
    // legal: 1 is the ideal gear; prior: self-locking worm gearboxes; physical: a single-start
    // steel-on-bronze worm of a few degrees' lead, dry (0.25) to well run in (0.6)
    {Effect::kWormEfficiency,
     "worm_efficiency",
     EffectSection::kPlant,
     "",
     {0.2, 1.0},
     {0.3, 0.5},
     {0.25, 0.6},
     1.0,
     &PlantEffects::worm_efficiency,
     "forward efficiency of the self-locking worm gearbox"},
    // legal: half the stall torque; prior: 1-8 % of the 400 N m stall torque; physical: none
    // at all up to the prior's top
    {Effect::kDragNm,
     "drag_nm",
     EffectSection::kPlant,
     "N m",
     {0.0, 200.0},
     {5.0, 30.0},
     {0.0, 30.0},
     20.0,
     &PlantEffects::drag_nm,
     "Coulomb drag at the joint (the MJCF's is 20)"},
    {Effect::kBacklashDeg,
     "backlash_deg",
     EffectSection::kPlant,
     "deg",
     {0.0, 10.0},
     {0.0, 3.0},
     {0.0, 3.0},
     0.0,
     &PlantEffects::backlash_deg,
     "play between gearbox output and link"},
    {Effect::kDeadbandV,
     "deadband_v",
     EffectSection::kPlant,
     "V",
     {0.0, 6.0},
     {0.0, 2.0},
     {0.0, 2.0},
     0.0,
     &PlantEffects::deadband_v,
     "H-bridge deadband"},
    // legal: up to a lead-acid battery on charge; prior: a 12 V one, empty to full
    {Effect::kSupplyV,
     "supply_v",
     EffectSection::kPlant,
     "V",
     {6.0, 14.4},
     {10.5, 12.6},
     {10.5, 12.6},
     12.0,
     &PlantEffects::supply_v,
     "battery voltage (above 12 V it clamps nothing)"},
    {Effect::kMassScale,
     "mass_scale",
     EffectSection::kPlant,
     "",
     kScaleLegal,
     {0.8, 1.4},
     {0.8, 1.4},
     1.0,
     &PlantEffects::mass_scale,
     "link masses and inertias"},
    {Effect::kKtScale,
     "kt_scale",
     EffectSection::kPlant,
     "",
     kScaleLegal,
     {0.8, 1.2},
     {0.8, 1.2},
     1.0,
     &PlantEffects::kt_scale,
     "motor torque constant"},
    // prior: hot windings; physical: copper from 20 % below nominal (tolerance, cold) to
    // +50 % (about 130 K above ambient at 0.39 %/K)
    {Effect::kResistanceScale,
     "resistance_scale",
     EffectSection::kPlant,
     "",
     kScaleLegal,
     {1.0, 1.4},
     {0.8, 1.5},
     1.0,
     &PlantEffects::resistance_scale,
     "winding resistance (hot windings)"},
    {Effect::kRotorInertiaScale,
     "rotor_inertia_scale",
     EffectSection::kPlant,
     "",
     kScaleLegal,
     {0.8, 1.4},
     {0.8, 1.4},
     1.0,
     &PlantEffects::rotor_inertia_scale,
     "rotor inertia"},
    {Effect::kDampingScale,
     "damping_scale",
     EffectSection::kPlant,
     "",
     kScaleLegal,
     {0.8, 1.4},
     {0.8, 1.4},
     1.0,
     &PlantEffects::damping_scale,
     "viscous friction"},
    // prior and physical: the I2C -> RS485 -> RS232 chain, none to 3 samples (30 ms)
    {Effect::kLatencySamples,
     "latency_samples",
     EffectSection::kSensors,
     "samples",
     {0.0, 20.0},
     {0.0, 3.0},
     {0.0, 3.0},
     0.0,
     &SensorConfig::latency_samples,
     "sensing-chain delay"},
}};

constexpr bool InEffectOrder() {
  for (size_t i = 0; i < kTable.size(); ++i) {
    if (kTable[i].effect != static_cast<Effect>(i)) return false;
  }
  return true;
}
static_assert(InEffectOrder(), "kTable's rows must be in Effect's order: EffectInfo indexes it");

[[noreturn]] void Misuse(const EffectEntry& e, const std::string& what) {
  throw std::logic_error("effect " + e.Path() + ": " + what);
}

// Variant visitor from lambdas.
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace

std::string_view EffectSectionKey(EffectSection section) {
  return section == EffectSection::kPlant ? "plant" : "sensors";
}

std::string EffectEntry::Path() const {
  return std::string(EffectSectionKey(section)) + "." + std::string(key);
}

std::string EffectEntry::Pointer() const {
  return "/" + std::string(EffectSectionKey(section)) + "/" + std::string(key);
}

std::span<const EffectEntry> Effects() { return kTable; }

const EffectEntry& EffectInfo(Effect effect) { return kTable.at(static_cast<size_t>(effect)); }

const EffectEntry* FindEffect(std::string_view key) {
  for (const EffectEntry& e : kTable) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

const EffectEntry& EffectOrThrow(std::string_view key, const std::string& file,
                                 const std::string& field) {
  if (const EffectEntry* e = FindEffect(key)) return *e;
  throw InputError(file, field,
                   "unknown effect '" + std::string(key) + "'; expected one of " + EffectKeys());
}

std::string EffectKeys() {
  std::string keys;
  for (const EffectEntry& e : kTable) keys += (keys.empty() ? "" : ", ") + std::string(e.key);
  return keys;
}

void CheckLevel(Effect effect, double value, const std::string& file, const std::string& field) {
  const EffectEntry& e = EffectInfo(effect);
  if (!e.legal.Contains(value) || (e.whole() && value != std::floor(value))) {
    throw InputError(file, field,
                     std::string("expected ") + (e.whole() ? "a whole number" : "a number") +
                         " in " + FormatRange(e.legal.min, e.legal.max, std::string(e.unit)) +
                         ", got " + FormatExact(value));
  }
}

std::optional<Vec3> EffectValue(Effect effect, const PlantEffects& plant,
                                const SensorConfig& sensors) {
  return std::visit(
      Overloaded{
          [&](Vec3 PlantEffects::*member) -> std::optional<Vec3> { return plant.*member; },
          [&](std::optional<Vec3> PlantEffects::*member) { return plant.*member; },
          [&](int SensorConfig::*member) -> std::optional<Vec3> {
            return Vec3::Constant(sensors.*member);
          },
      },
      EffectInfo(effect).field);
}

void SetEffect(Effect effect, double value, PlantEffects& plant, SensorConfig& sensors) {
  const EffectEntry& e = EffectInfo(effect);
  if (!e.legal.Contains(value) || (e.whole() && value != std::floor(value))) {
    Misuse(e, "not a legal level: " + FormatExact(value));
  }
  std::visit(
      Overloaded{
          [&](Vec3 PlantEffects::*member) { plant.*member = Vec3::Constant(value); },
          [&](std::optional<Vec3> PlantEffects::*member) { plant.*member = Vec3::Constant(value); },
          [&](int SensorConfig::*member) { sensors.*member = static_cast<int>(value); },
      },
      e.field);
}

void SetEffect(Effect effect, const Vec3& value, PlantEffects& plant) {
  const EffectEntry& e = EffectInfo(effect);
  std::visit(Overloaded{
                 [&](Vec3 PlantEffects::*member) { plant.*member = value; },
                 [&](std::optional<Vec3> PlantEffects::*member) { plant.*member = value; },
                 [&](int SensorConfig::*) { Misuse(e, "not a per-joint effect"); },
             },
             e.field);
}

void SetOff(Effect effect, PlantEffects& plant, SensorConfig& sensors) {
  const EffectEntry& e = EffectInfo(effect);
  std::visit(Overloaded{
                 [&](Vec3 PlantEffects::*member) { plant.*member = Vec3::Constant(e.off); },
                 [&](std::optional<Vec3> PlantEffects::*member) { (plant.*member).reset(); },
                 [&](int SensorConfig::*member) { sensors.*member = static_cast<int>(e.off); },
             },
             e.field);
}

void SetAllOff(PlantEffects& plant, SensorConfig& sensors) {
  for (const EffectEntry& e : kTable) SetOff(e.effect, plant, sensors);
}

}  // namespace eodbench
