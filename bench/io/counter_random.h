#ifndef EODBENCH_BENCH_IO_COUNTER_RANDOM_H_
#define EODBENCH_BENCH_IO_COUNTER_RANDOM_H_

#include <cstdint>
#include <string_view>
#include <vector>

namespace eodbench {

// A counter-based generator: the draw for (seed, index, stream) is a pure function of the three,
// Philox4x64-10 (Random123) keyed by (seed, FNV-1a-64(stream)) at counter (index, 0, 0, 0). No
// state is carried from one draw to the next, so a draw is the same whatever was drawn before it,
// in whichever thread or process. Campaigns draw field f of sample i as (seed, i, f)
// (bench/campaign/sampler.h); identification draws its Latin hypercube this way too.

// Two independent uniforms in [0, 1) (53 bits each).
struct UniformPair {
  double u1 = 0.0;
  double u2 = 0.0;
};
UniformPair CounterUniforms(std::uint64_t seed, std::uint64_t index, std::string_view stream);

// One coordinate of an n-point Latin hypercube in [0, 1): point i lies in stratum perm(i) of n
// at a uniform position inside it, where perm sorts the first uniforms of (seed, i, stream) and
// the position is the second. A pure function of (n, seed, stream); a hypercube takes one
// stream per coordinate.
std::vector<double> LatinHypercubeCoordinate(int n, std::uint64_t seed, std::string_view stream);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IO_COUNTER_RANDOM_H_
