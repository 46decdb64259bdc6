// Tremor as a sum of sinusoids.
#include "simulator/motion/tremor.hpp"

#include <cmath>
#include <numbers>

namespace handgrid::sim {

Tremor::Tremor(double rms_m, RandomSource& random) {
  // Equal amplitudes a give rms a·sqrt(K/2).
  const double amplitude_m = rms_m * std::sqrt(2.0 / kComponents);
  for (auto& axis : axes_) {
    for (Component& component : axis) {
      component.amplitude_m = amplitude_m;
      component.angular_rate_rad_s = 2.0 * std::numbers::pi * random.uniform(1.5, 9.0);
      component.phase_rad = random.uniform(0.0, 2.0 * std::numbers::pi);
    }
  }
}

cv::Vec3d Tremor::at(double t_s) const {
  cv::Vec3d offset;
  for (int i = 0; i < 3; ++i) {
    for (const Component& c : axes_[i]) {
      offset[i] += c.amplitude_m * std::sin(c.angular_rate_rad_s * t_s + c.phase_rad);
    }
  }
  return offset;
}

}  // namespace handgrid::sim
