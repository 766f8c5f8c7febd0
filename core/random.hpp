#pragma once
// Seeded, replayable randomness: every stream is derived from (seed, index) so that a campaign's
// run k draws the same numbers whatever the thread count or shard.
#include <cstdint>
#include <random>

namespace smcv::core {

using Rng = std::mt19937_64;

// SplitMix64 finalizer: decorrelates neighbouring (seed, index) pairs.
constexpr std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

inline Rng make_rng(std::uint64_t seed, std::uint64_t index) { return Rng(mix_seed(seed, index)); }

inline double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

}  // namespace smcv::core
