// Physiological tremor and postural sway of a palm: a sum of a few sinusoids per axis with random
// frequencies (1.5–9 Hz) and phases, a band-limited noise with a chosen rms. A function of time
// rather than a filter state, so any frame can be evaluated on its own.
#pragma once

#include "simulator/motion/random_source.hpp"

#include <opencv2/core.hpp>

#include <array>

namespace handgrid::sim {

class Tremor {
 public:
  Tremor(double rms_m, RandomSource& random);
  cv::Vec3d at(double t_s) const;

 private:
  static constexpr int kComponents = 5;
  struct Component {
    double amplitude_m;
    double angular_rate_rad_s;
    double phase_rad;
  };
  std::array<std::array<Component, kComponents>, 3> axes_{};
};

}  // namespace handgrid::sim
