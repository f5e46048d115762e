#include "bench/sensitivity/effects.h"

#include <array>
#include <cmath>

#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/scenario/scenario.h"
#include "bench/scenario/set_at_pointer.h"

namespace eodbench {
namespace {

// The plausible ranges are those of scenarios/README.md's `plant` table and of
// sensors.latency_samples; the legal ones are bench/scenario/scenario.h's.
constexpr std::array<Effect, 11> kEffects = {{
    {"worm_efficiency", "/plant/worm_efficiency", "", 1.0, kMinWormEfficiency, 1.0, 0.3, 0.5,
     false, "forward efficiency of the self-locking worm gearbox"},
    {"drag_nm", "/plant/drag_nm", "N m", 20.0, 0.0, kMaxDragNm, 5.0, 30.0, false,
     "Coulomb drag at the joint (the MJCF's is 20)"},
    {"backlash_deg", "/plant/backlash_deg", "deg", 0.0, 0.0, kMaxBacklashDeg, 0.5, 3.0, false,
     "play between gearbox output and link"},
    {"deadband_v", "/plant/deadband_v", "V", 0.0, 0.0, kMaxDeadbandV, 0.5, 2.0, false,
     "H-bridge deadband"},
    {"supply_v", "/plant/supply_v", "V", 12.0, kMinSupplyV, kMaxSupplyV, 10.5, 12.6, false,
     "battery voltage (above 12 V it clamps nothing)"},
    {"mass_scale", "/plant/mass_scale", "", 1.0, kMinScale, kMaxScale, 0.8, 1.4, false,
     "link masses and inertias"},
    {"kt_scale", "/plant/kt_scale", "", 1.0, kMinScale, kMaxScale, 0.8, 1.2, false,
     "motor torque constant"},
    {"resistance_scale", "/plant/resistance_scale", "", 1.0, kMinScale, kMaxScale, 1.0, 1.4,
     false, "winding resistance (hot windings)"},
    {"rotor_inertia_scale", "/plant/rotor_inertia_scale", "", 1.0, kMinScale, kMaxScale, 0.8,
     1.4, false, "rotor inertia"},
    {"damping_scale", "/plant/damping_scale", "", 1.0, kMinScale, kMaxScale, 0.8, 1.4, false,
     "viscous friction"},
    {"latency_samples", "/sensors/latency_samples", "samples", 0.0, 0.0,
     static_cast<double>(kMaxLatencySamples), 1.0, 3.0, true, "sensing-chain delay"},
}};

}  // namespace

std::span<const Effect> Effects() { return kEffects; }

const Effect& FindEffect(std::string_view key, const std::string& file, const std::string& field) {
  std::string known;
  for (const Effect& e : kEffects) {
    if (e.key == key) return e;
    known += (known.empty() ? "" : ", ") + std::string(e.key);
  }
  throw InputError(file, field, "unknown effect '" + std::string(key) + "'; expected one of " + known);
}

void CheckLevel(const Effect& effect, double value, const std::string& file,
                const std::string& field) {
  const bool whole_ok = !effect.whole || value == std::floor(value);
  if (!std::isfinite(value) || value < effect.legal_min || value > effect.legal_max || !whole_ok) {
    throw InputError(file, field,
                     std::string("expected ") + (effect.whole ? "a whole number" : "a number") +
                         " in " + FormatRange(effect.legal_min, effect.legal_max, std::string(effect.unit)) +
                         ", got " + FormatExact(value));
  }
}

nlohmann::json StripEffects(const nlohmann::json& scenario) {
  nlohmann::json stripped = scenario;
  stripped.erase("plant");
  auto sensors = stripped.find("sensors");
  if (sensors != stripped.end() && sensors->is_object()) sensors->erase("latency_samples");
  return stripped;
}

nlohmann::json WithEffect(const nlohmann::json& stripped, const Effect& effect, double value) {
  nlohmann::json document = stripped;
  if (effect.pointer.starts_with("/sensors/")) {
    // The shorthand "sensors": "realistic" (or absent) becomes the object it stands for.
    auto sensors = document.find("sensors");
    if (sensors == document.end()) {
      document["sensors"] = nlohmann::json::object();
    } else if (sensors->is_string()) {
      *sensors = nlohmann::json{{"mode", *sensors}};
    }
  }
  const nlohmann::json json_value =
      effect.whole ? nlohmann::json(static_cast<long long>(value)) : nlohmann::json(value);
  SetAtPointer(document, std::string(effect.pointer), json_value);
  return document;
}

}  // namespace eodbench
