// A tiny deterministic PRNG (splitmix64) so native and wasm builds draw the same numbers;
// std::uniform_*_distribution is implementation-defined and would not.
#pragma once
#include <cstdint>

namespace rn {

struct Random {
  uint64_t state;
  explicit Random(uint64_t seed) : state(seed) {}
  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform integer in [0, n), n > 0.
  uint32_t below(uint32_t n) { return static_cast<uint32_t>(next() % n); }
  // Uniform double in [0, 1).
  double uniform() { return (next() >> 11) * (1.0 / 9007199254740992.0); }
};

}  // namespace rn
