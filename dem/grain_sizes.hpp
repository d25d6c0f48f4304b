#pragma once
// Grain diameters: uniform in [d (1 - p), d (1 + p)] (the paper: p = 0.1, "to prevent crystallization").
// The generator is splitmix64 with our own conversion to [0, 1), so a seed gives the same grains with any
// standard library.
#include <cstdint>

namespace wallforce::dem {

struct SplitMix64 {
  std::uint64_t state = 0;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  bool operator==(const SplitMix64&) const = default;
};

inline double draw_diameter(SplitMix64& rng, double d_mean, double polydispersity) {
  return d_mean * (1.0 + polydispersity * (2.0 * rng.uniform() - 1.0));
}

}  // namespace wallforce::dem
