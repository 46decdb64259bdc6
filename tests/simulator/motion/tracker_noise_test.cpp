// Tracker-like noise has the promised statistics: sd, correlation, dropouts, lag.
#include "simulator/motion/tracker_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace handgrid::sim {
namespace {

constexpr double kFps = 60.0;

TEST(MotionTrackerNoise, CorrelatedErrorWithTheRequestedSpread) {
  TrackerNoiseOptions options;
  options.lag_s = 0.0;
  options.dropout_rate_hz = 0.0;
  const std::vector<cv::Vec3d> truth(60000, cv::Vec3d(0.8, 0.1, 0.1));
  const auto noisy = add_tracker_noise(truth, kFps, options, 1);
  ASSERT_EQ(noisy.size(), truth.size());
  double sum_sq = 0.0;
  double lag_product = 0.0;
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    const double e = noisy[i][0] - truth[i][0];
    sum_sq += e * e;
    if (i > 0) lag_product += e * (noisy[i - 1][0] - truth[i - 1][0]);
  }
  const double variance = sum_sq / noisy.size();
  EXPECT_NEAR(std::sqrt(variance), options.sigma_m[0], 0.2 * options.sigma_m[0]);
  const double correlation = lag_product / (noisy.size() - 1) / variance;
  EXPECT_NEAR(correlation, std::exp(-1.0 / kFps / options.correlation_s), 0.05);
}

TEST(MotionTrackerNoise, DropoutsRepeatTheLastValue) {
  TrackerNoiseOptions options;
  options.dropout_rate_hz = 1.0;
  std::vector<cv::Vec3d> truth;
  for (int i = 0; i < 6000; ++i) truth.emplace_back(0.5 + 0.0001 * i, 0.1, 0.1);
  const auto noisy = add_tracker_noise(truth, kFps, options, 2);
  int repeats = 0;
  for (std::size_t i = 1; i < noisy.size(); ++i) repeats += noisy[i] == noisy[i - 1];
  // About one dropout of ~0.15 s per second: roughly 13 % of the frames.
  EXPECT_GT(repeats, 300);
  EXPECT_LT(repeats, 1500);
}

TEST(MotionTrackerNoise, LagTrailsAMovingHand) {
  TrackerNoiseOptions options;
  options.sigma_m = {0.0, 0.0, 0.0};
  options.dropout_rate_hz = 0.0;
  std::vector<cv::Vec3d> truth;
  for (int i = 0; i < 600; ++i) truth.emplace_back(0.5 + 0.5 * i / kFps, 0.1, 0.1);  // 0.5 m/s
  const auto out = add_tracker_noise(truth, kFps, options, 3);
  const double trail_m = truth.back()[0] - out.back()[0];
  // A first-order lag of τ trails a constant speed v by about v·τ.
  EXPECT_NEAR(trail_m, 0.5 * options.lag_s, 0.005);
}

TEST(MotionTrackerNoise, DeterministicForASeed) {
  const std::vector<cv::Vec3d> truth(500, cv::Vec3d(0.8, 0.1, 0.1));
  const TrackerNoiseOptions options;
  EXPECT_EQ(add_tracker_noise(truth, kFps, options, 4), add_tracker_noise(truth, kFps, options, 4));
  EXPECT_NE(add_tracker_noise(truth, kFps, options, 4), add_tracker_noise(truth, kFps, options, 5));
}

}  // namespace
}  // namespace handgrid::sim
