// Lag, AR(1) error and dropouts on a position sequence.
#include "simulator/motion/tracker_noise.hpp"

#include "simulator/motion/random_source.hpp"

#include <cmath>

namespace handgrid::sim {

std::vector<cv::Vec3d> add_tracker_noise(const std::vector<cv::Vec3d>& truth_m, double fps,
                                         const TrackerNoiseOptions& options, std::uint64_t seed) {
  RandomSource random(seed);
  const double dt_s = 1.0 / fps;
  const double follow = options.lag_s > 0.0 ? 1.0 - std::exp(-dt_s / options.lag_s) : 1.0;
  const double rho = std::exp(-dt_s / options.correlation_s);
  const double innovation = std::sqrt(1.0 - rho * rho);
  const double dropout_start_probability = options.dropout_rate_hz * dt_s;

  std::vector<cv::Vec3d> out;
  out.reserve(truth_m.size());
  cv::Vec3d smoothed;
  cv::Vec3d error;
  int dropout_frames_left = 0;
  for (std::size_t i = 0; i < truth_m.size(); ++i) {
    if (i == 0) {
      smoothed = truth_m[0];
      for (int axis = 0; axis < 3; ++axis) error[axis] = random.normal(0.0, options.sigma_m[axis]);
    } else {
      smoothed += (truth_m[i] - smoothed) * follow;
      for (int axis = 0; axis < 3; ++axis) {
        error[axis] = rho * error[axis] + innovation * random.normal(0.0, options.sigma_m[axis]);
      }
    }
    if (dropout_frames_left == 0 && i > 0 && random.chance(dropout_start_probability)) {
      dropout_frames_left = static_cast<int>(
          std::lround(random.uniform(options.dropout_min_s, options.dropout_max_s) * fps));
    }
    if (dropout_frames_left > 0) {
      --dropout_frames_left;
      out.push_back(out.back());
    } else {
      out.push_back(smoothed + error);
    }
  }
  return out;
}

}  // namespace handgrid::sim
