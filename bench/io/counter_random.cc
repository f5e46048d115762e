#include "bench/io/counter_random.h"

#include <Random123/philox.h>

#include <algorithm>
#include <numeric>

namespace eodbench {
namespace {

// FNV-1a, 64 bit: a documented, stable hash of a stream's name.
std::uint64_t Fnv1a64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

double UnitInterval(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;  // [0, 1), 53 bits
}

}  // namespace

UniformPair CounterUniforms(std::uint64_t seed, std::uint64_t index, std::string_view stream) {
  r123::Philox4x64 generator;
  const r123::Philox4x64::key_type key = {{seed, Fnv1a64(stream)}};
  const r123::Philox4x64::ctr_type counter = {{index, 0, 0, 0}};
  const r123::Philox4x64::ctr_type out = generator(counter, key);
  return {UnitInterval(out[0]), UnitInterval(out[1])};
}

std::vector<double> LatinHypercubeCoordinate(int n, std::uint64_t seed, std::string_view stream) {
  std::vector<double> keys(n);
  std::vector<double> offsets(n);
  for (int i = 0; i < n; ++i) {
    const UniformPair u = CounterUniforms(seed, static_cast<std::uint64_t>(i), stream);
    keys[i] = u.u1;
    offsets[i] = u.u2;
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return keys[a] < keys[b]; });
  std::vector<double> coordinate(n);
  for (int stratum = 0; stratum < n; ++stratum) {
    coordinate[order[stratum]] = (stratum + offsets[order[stratum]]) / n;
  }
  return coordinate;
}

}  // namespace eodbench
