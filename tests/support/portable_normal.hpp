#pragma once
// Normal deviates whose stream is the same with every standard library (issue 21, item 4):
// std::mt19937_64's output is fixed by the standard, std::normal_distribution's algorithm is not, so a
// seeded test that draws from it meets or misses its thresholds differently on another platform. Box-Muller
// on the generator's 53 high bits, one deviate per pair of draws.
#include <cmath>
#include <cstdint>
#include <random>

namespace wallforce::test {

class PortableNormal {
 public:
  PortableNormal(std::uint64_t seed, double mean = 0.0, double sigma = 1.0) : rng_(seed), mean_(mean), sigma_(sigma) {}
  double operator()() {
    const double u1 = 1.0 - uniform(), u2 = uniform();  // u1 in (0, 1]
    return mean_ + sigma_ * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  std::mt19937_64 rng_;
  double mean_, sigma_;
};

}  // namespace wallforce::test
