#pragma once
// Reproducible random numbers for the generator: std::mt19937_64's sequence is fixed by the standard,
// the <random> distributions are not (their output differs between standard libraries), so integers and
// uniforms are made here from the raw bits.
#include <cstdint>
#include <random>

namespace mapsim {

// Uniform in (0, 1) from the top 53 bits; never 0, so Box-Muller's log() stays finite.
inline double uniform_open01(std::mt19937_64& rng) {
  return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
}

// Uniform in [0, n): draws below 2^64 mod n are rejected so that every residue is equally likely.
inline uint64_t uniform_below(std::mt19937_64& rng, uint64_t n) {
  const uint64_t rejected = (0 - n) % n;
  for (;;)
    if (const uint64_t r = rng(); r >= rejected) return r % n;
}

// A seed of its own for each (seed, a, b), e.g. (dataset seed, frame, agent): splitmix64's finaliser
// over the three, so neighbouring frames get unrelated streams.
inline uint64_t mix_seed(uint64_t seed, uint64_t a, uint64_t b) {
  uint64_t z = seed;
  for (uint64_t word : {a, b}) {
    z += 0x9e3779b97f4a7c15ULL + word;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
  }
  return z;
}

inline std::mt19937_64 seeded_rng(uint64_t seed) {
  std::seed_seq sequence{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32)};
  return std::mt19937_64(sequence);
}

}  // namespace mapsim
