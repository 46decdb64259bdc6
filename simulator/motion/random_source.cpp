// Portable distributions over std::mt19937_64 (Box-Muller normals, inversion exponentials).
#include "simulator/motion/random_source.hpp"

#include <cmath>
#include <numbers>

namespace handgrid::sim {

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double RandomSource::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double RandomSource::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

int RandomSource::uniform_int(int lo, int hi) {
  const int span = hi - lo + 1;
  const int offset = static_cast<int>(uniform() * span);
  return lo + (offset < span ? offset : span - 1);
}

double RandomSource::normal(double mean, double sd) {
  // One Box-Muller draw per call (the pair's second value is discarded) keeps the stream simple.
  const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
  const double u2 = uniform();
  return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double RandomSource::bounded_normal(double mean, double sd, double limit_sd) {
  for (;;) {
    const double z = normal(0.0, 1.0);
    if (std::abs(z) <= limit_sd) return mean + sd * z;
  }
}

double RandomSource::lognormal_factor(double sd_log) {
  return std::exp(bounded_normal(0.0, sd_log, 2.5));
}

double RandomSource::exponential(double mean) { return -mean * std::log(1.0 - uniform()); }

bool RandomSource::chance(double probability) { return uniform() < probability; }

}  // namespace handgrid::sim
