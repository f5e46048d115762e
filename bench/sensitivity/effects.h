#ifndef EODBENCH_BENCH_SENSITIVITY_EFFECTS_H_
#define EODBENCH_BENCH_SENSITIVITY_EFFECTS_H_

#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace eodbench {

// The real arm's imperfections that the sensitivity study moves one at a time
// (bench/sensitivity/README.md). Each is one scenario key, with the value that means "off"
// (the ideal plant), its legal range (what a scenario accepts, bench/scenario/scenario.h) and
// the plausible range of the real arm (scenarios/README.md, models/README.md), whose two ends
// are the study's default levels.
struct Effect {
  std::string_view key;      // the study's name for it, the scenario key's last part
  std::string_view pointer;  // where it goes in a scenario document (a JSON pointer)
  std::string_view unit;     // "" for a ratio
  double off = 0.0;          // the ideal plant's value
  double legal_min = 0.0;
  double legal_max = 0.0;
  double low = 0.0;          // plausible range, low end
  double high = 0.0;         // plausible range, high end
  bool whole = false;        // only whole numbers (latency in samples)
  std::string_view meaning;  // a few words for the report
};

// Every effect, in report order.
std::span<const Effect> Effects();

// The effect called `key`; InputError naming `file` and `field` and listing the known keys if
// there is none.
const Effect& FindEffect(std::string_view key, const std::string& file, const std::string& field);

// Checks that `value` is a legal level of `effect`; InputError naming `file` and `field`, with
// the legal range, otherwise.
void CheckLevel(const Effect& effect, double value, const std::string& file,
                const std::string& field);

// The scenario document with every effect stripped: no "plant" object (the MJCF's drag, the
// ideal gear, motor and links) and no sensors.latency_samples. The payload, its attach time
// and the torque pulses stay: they are what the scenario asks of the arm, not imperfections
// of it.
nlohmann::json StripEffects(const nlohmann::json& scenario);

// `stripped` (StripEffects') with `effect` set to `value` on every joint.
nlohmann::json WithEffect(const nlohmann::json& stripped, const Effect& effect, double value);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_SENSITIVITY_EFFECTS_H_
