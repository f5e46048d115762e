#include "bench/campaign/sampler.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "bench/io/input_error.h"
#include "bench/scenario/set_at_pointer.h"

namespace eodbench {

nlohmann::json DrawValue(const Distribution& d, const UniformPair& u) {
  switch (d.kind) {
    case Distribution::Kind::kUniform:
      return d.a + (d.b - d.a) * u.u1;
    case Distribution::Kind::kLogUniform: {
      const double la = std::log(d.a), lb = std::log(d.b);
      return std::clamp(std::exp(la + (lb - la) * u.u1), d.a, d.b);
    }
    case Distribution::Kind::kNormal: {
      const double radius = std::sqrt(-2.0 * std::log(1.0 - u.u1));  // 1 - u1 in (0, 1]
      double x = d.a + d.b * radius * std::cos(2.0 * std::numbers::pi * u.u2);
      if (d.clip_low) x = std::max(x, *d.clip_low);
      if (d.clip_high) x = std::min(x, *d.clip_high);
      return x;
    }
    case Distribution::Kind::kChoice: {
      const size_t n = d.choices.size();
      const size_t k = std::min(n - 1, static_cast<size_t>(u.u1 * static_cast<double>(n)));
      return d.choices[k];
    }
  }
  return nullptr;
}

std::vector<nlohmann::json> DrawSample(const Campaign& campaign, std::uint64_t sample) {
  std::vector<nlohmann::json> values;
  values.reserve(campaign.vary.size());
  for (const VariedField& field : campaign.vary) {
    values.push_back(
        DrawValue(field.distribution, CounterUniforms(campaign.seed, sample, field.pointer)));
  }
  return values;
}

nlohmann::json SampleScenario(const Campaign& campaign, size_t scenario,
                              const std::vector<nlohmann::json>& values) {
  nlohmann::json document = campaign.scenarios[scenario].source;
  const std::string in = "in " + campaign.scenarios[scenario].name + ": ";
  // A pair, not a structured binding: clang 14 cannot capture a binding in a lambda.
  for (const auto& set : campaign.set) {
    Translate<std::invalid_argument>({campaign.file, "set." + set.first, in},
                                     [&] { SetAtPointer(document, set.first, set.second); });
  }
  for (size_t k = 0; k < campaign.vary.size(); ++k) {
    const std::string& pointer = campaign.vary[k].pointer;
    Translate<std::invalid_argument>({campaign.file, "vary." + pointer, in},
                                     [&] { SetAtPointer(document, pointer, values[k]); });
  }
  return document;
}

}  // namespace eodbench
