#ifndef EODBENCH_BENCH_CAMPAIGN_SAMPLER_H_
#define EODBENCH_BENCH_CAMPAIGN_SAMPLER_H_

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "bench/campaign/campaign.h"
#include "bench/io/counter_random.h"

namespace eodbench {

// The draws of a campaign, from the counter-based generator (bench/io/counter_random.h): the
// value of field f in sample i is drawn from CounterUniforms(seed, i, f). So it is the same for
// every controller, thread count, shard split and resume, and adding a field to `vary` does not
// change the draws of the others.

// The value of `distribution` for the uniforms (campaigns/README.md):
//   uniform    a + (b - a) u1
//   loguniform exp(ln a + (ln b - ln a) u1)
//   normal     mu + sigma sqrt(-2 ln(1 - u1)) cos(2 pi u2), then clipped to [low, high]
//   choice     choices[floor(n u1)]
nlohmann::json DrawValue(const Distribution& distribution, const UniformPair& u);

// The drawn value of every varied field of `sample`, in campaign.vary's order.
std::vector<nlohmann::json> DrawSample(const Campaign& campaign, std::uint64_t sample);

// The scenario document of `scenario` for sample `sample`: the base file, the campaign's
// `set`, then the drawn `values` (DrawSample). InputError naming the campaign's field if a
// value cannot go where its pointer says (drawn values together can put one in another's way).
nlohmann::json SampleScenario(const Campaign& campaign, size_t scenario,
                              const std::vector<nlohmann::json>& values);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CAMPAIGN_SAMPLER_H_
