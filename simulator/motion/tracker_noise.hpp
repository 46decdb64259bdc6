// Makes true palm positions look like a camera tracker's output (paper III: error sd ≈ 2 cm, a
// Kalman-filtered estimate), for training and evaluating the recogniser on realistic input:
//  - lag: first-order smoothing with time constant lag_s, as a constant-velocity filter trails a
//    moving hand;
//  - temporally correlated Gaussian error: per axis an AR(1) process with sd sigma_m and
//    correlation time correlation_s (the error drifts rather than flickering frame to frame);
//  - dropouts: short stretches (dropout_min_s..dropout_max_s, starting at dropout_rate_hz on
//    average) where the tracker lost the hand and repeats its last output.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace handgrid::sim {

struct TrackerNoiseOptions {
  cv::Vec3d sigma_m{0.010, 0.009, 0.013};
  double correlation_s = 0.075;
  double lag_s = 0.03;
  double dropout_rate_hz = 0.15;
  double dropout_min_s = 0.05;
  double dropout_max_s = 0.25;
};

// truth_m sampled at fps; deterministic for the seed.
std::vector<cv::Vec3d> add_tracker_noise(const std::vector<cv::Vec3d>& truth_m, double fps,
                                         const TrackerNoiseOptions& options, std::uint64_t seed);

}  // namespace handgrid::sim
