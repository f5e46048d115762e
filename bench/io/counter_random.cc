#include "bench/io/counter_random.h"

#include <Random123/philox.h>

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

}  // namespace eodbench
