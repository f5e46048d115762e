#include "bench/catalog/tuning_box.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bench/io/format.h"

namespace eodbench {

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
      throw std::invalid_argument(at + "expected finite lower < upper, got [" +
                                  FormatExact(t.lower) + ", " + FormatExact(t.upper) + "]");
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
