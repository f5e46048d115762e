#include "bench/tuning/tuning_box.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bench/io/format.h"

namespace eodbench {

TuningBox BuiltinTuningBox(std::string_view law) {
  // One value for all three joints; start = the provisional value before tuning. ABFTSMC
  // keeps Table 3 and tunes only its learning rate.
  if (law == "pid") {
    return {{"kp", 10.0, 3000.0, true, 300.0},
            {"ki", 1.0, 1e4, true, 600.0},
            {"kd", 0.05, 100.0, true, 5.0}};
  }
  if (law == "rcsmc") {
    return {{"c", 1.0, 100.0, true, 10.0},
            {"k1", 0.5, 200.0, true, 10.0},
            {"k2", 0.05, 100.0, true, 2.0},
            {"observer_bandwidth", 5.0, 300.0, true, 40.0}};
  }
  if (law == "abftsmc") return {{"learning_rate", 0.1, 1e4, true, 20.0}};
  if (law == "ctpd") return {{"kp", 10.0, 5000.0, true, 400.0}, {"kd", 1.0, 200.0, true, 40.0}};
  return {};
}

void ValidateTuningBox(const TuningBox& box, const ParameterList& parameters) {
  for (size_t k = 0; k < box.size(); ++k) {
    const TunedParameter& t = box[k];
    const std::string at = "'" + t.name + "': ";
    const Parameter* p = FindParameter(parameters, t.name);
    if (p == nullptr) {
      std::string names;
      for (const Parameter& q : parameters) names += (names.empty() ? "" : ", ") + q.name;
      throw std::invalid_argument(at + "expected one of the law's parameters (" + names + ")");
    }
    for (size_t i = 0; i < k; ++i) {
      if (box[i].name == t.name) throw std::invalid_argument(at + "given twice; expected once");
    }
    if (!(std::isfinite(t.lower) && std::isfinite(t.upper) && t.lower < t.upper)) {
      throw std::invalid_argument(at + "expected finite lower < upper, got [" + FormatExact(t.lower) +
                                  ", " + FormatExact(t.upper) + "]");
    }
    if (t.lower < p->min || t.upper > p->max) {
      throw std::invalid_argument(at + "expected a box within the parameter's range " +
                                  FormatRange(p->min, p->max, p->unit) + ", got [" +
                                  FormatExact(t.lower) + ", " + FormatExact(t.upper) + "]");
    }
    if (t.log && !(t.lower > 0.0)) {
      throw std::invalid_argument(at + "a log scale needs lower > 0, got " + FormatExact(t.lower));
    }
    if (!(t.start >= t.lower && t.start <= t.upper)) {  // NaN fails
      throw std::invalid_argument(at + "expected a start in [" + FormatExact(t.lower) + ", " +
                                  FormatExact(t.upper) + "], got " + FormatExact(t.start));
    }
  }
}

}  // namespace eodbench
