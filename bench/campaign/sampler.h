#ifndef EODBENCH_BENCH_CAMPAIGN_SAMPLER_H_
#define EODBENCH_BENCH_CAMPAIGN_SAMPLER_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "bench/campaign/campaign.h"

namespace eodbench {

// The draws of a campaign, from a counter-based generator: the value of field f in sample i is
// a pure function of (seed, i, f), Philox4x64-10 (Random123) keyed by (seed, FNV-1a-64(f)) at
// counter (i, 0, 0, 0). So it is the same for every controller, thread count, shard split and
// resume, and adding a field to `vary` does not change the draws of the others.

// Two independent uniforms in [0, 1) (53 bits each) for field `pointer` of sample `sample`.
struct UniformPair {
  double u1 = 0.0;
  double u2 = 0.0;
};
UniformPair CampaignUniforms(std::uint64_t seed, std::uint64_t sample, std::string_view pointer);

// The value of `distribution` for the uniforms (campaigns/README.md):
//   uniform    a + (b - a) u1
//   loguniform exp(ln a + (ln b - ln a) u1)
//   normal     mu + sigma sqrt(-2 ln(1 - u1)) cos(2 pi u2), then clipped to [low, high]
//   choice     choices[floor(n u1)]
nlohmann::json DrawValue(const Distribution& distribution, const UniformPair& u);

// The drawn value of every varied field of `sample`, in campaign.vary's order.
std::vector<nlohmann::json> DrawSample(const Campaign& campaign, std::uint64_t sample);

// Writes `value` at `pointer` in the scenario document `scenario`. Missing objects on the way
// are created; an index into a number (a per-joint value given as one number) expands it to
// [v, v, v] first. Throws std::invalid_argument saying what is in the way otherwise.
void SetAtPointer(nlohmann::json& scenario, const std::string& pointer, const nlohmann::json& value);

// The scenario document of `scenario` for sample `sample`: the base file, the campaign's
// `set`, then the drawn `values` (DrawSample).
nlohmann::json SampleScenario(const Campaign& campaign, size_t scenario,
                              const std::vector<nlohmann::json>& values);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CAMPAIGN_SAMPLER_H_
