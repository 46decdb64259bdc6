// The simulator's one source of randomness: std::mt19937_64 with hand-written distributions, so a
// seed gives the same worker on every standard library (std::normal_distribution and friends are
// implementation-defined; these are not).
#pragma once

#include <cstdint>
#include <random>

namespace handgrid::sim {

// SplitMix64 finaliser of seed + stream: independent, reproducible seeds for sub-generators.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream);

class RandomSource {
 public:
  explicit RandomSource(std::uint64_t seed) : engine_(seed) {}

  double uniform();  // [0, 1), 53 bits
  double uniform(double lo, double hi);
  int uniform_int(int lo, int hi);  // inclusive
  double normal(double mean, double sd);
  // Normal, redrawn until within mean ± limit_sd·sd (scatter that never lands absurdly far).
  double bounded_normal(double mean, double sd, double limit_sd);
  // Log-normal factor with median 1: multiplicative variation of a duration.
  double lognormal_factor(double sd_log);
  double exponential(double mean);
  bool chance(double probability);
  std::uint64_t next_seed() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace handgrid::sim
