// Episode seeds: derived from (base seed, episode index) only, so a run's results do not depend on how
// its episodes are split over processes (docs/design.md §3).
#pragma once

#include <cstdint>

namespace vsgrasp::runs {

/// SplitMix64 finaliser: a bijective 64-bit mix with good avalanche.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// The seed of episode `index` of a run with base seed `base_seed`.
constexpr std::uint64_t episode_seed(std::uint64_t base_seed, std::uint64_t index) {
  return splitmix64(splitmix64(base_seed) ^ (index * 0xd1b54a32d192ed03ULL));
}

}  // namespace vsgrasp::runs
