// Kalman filter and the track life cycle.
#include "algorithms/tracker/hand_kalman.hpp"
#include "algorithms/tracker/hand_track.hpp"

#include <gtest/gtest.h>

namespace handgrid::tracker {
namespace {

constexpr std::int64_t kFrame_us = 16667;  // 60 fps

TEST(TrackerHandKalman, ConstantVelocityInputConverges) {
  HandKalman filter;
  const cv::Vec3d start(0.6, 0.0, 0.05), velocity(0.3, -0.2, 0.1);
  filter.initialise(start);
  const double dt = 1.0 / 60.0;
  for (int k = 1; k <= 120; ++k) {
    filter.predict(dt);
    ASSERT_TRUE(filter.update(start + k * dt * velocity));
  }
  EXPECT_LT(cv::norm(filter.velocity_m_s() - velocity), 0.01);
  EXPECT_LT(cv::norm(filter.position_m() - (start + 2.0 * velocity)), 0.001);
}

TEST(TrackerHandKalman, GatedOutlierIsRejected) {
  HandKalman filter;
  filter.initialise({0.8, 0.1, 0.1});
  for (int k = 0; k < 30; ++k) {
    filter.predict(1.0 / 60.0);
    filter.update({0.8, 0.1, 0.1});
  }
  filter.predict(1.0 / 60.0);
  const cv::Vec3d before = filter.position_m();
  EXPECT_GT(filter.gate_distance2({1.3, 0.1, 0.1}), 16.27);
  EXPECT_FALSE(filter.update({1.3, 0.1, 0.1}));
  EXPECT_EQ(filter.position_m(), before);
  EXPECT_TRUE(filter.update({0.81, 0.1, 0.1}));
}

TEST(TrackerHandKalman, StoppingMotionAlongADirectionRemovesOnlyTheApproach) {
  HandKalman filter;
  const cv::Vec3d start(0.6, 0.1, 0.05), velocity(0.6, 0.2, 0.0);
  filter.initialise(start);
  const double dt = 1.0 / 60.0;
  for (int k = 1; k <= 120; ++k) {
    filter.predict(dt);
    ASSERT_TRUE(filter.update(start + k * dt * velocity));
  }
  const cv::Vec3d position = filter.position_m();
  // Moving away from a point behind it: nothing to stop.
  filter.stop_motion_along({-0.3, 0.0, 0.0});
  EXPECT_LT(cv::norm(filter.velocity_m_s() - velocity), 0.01);
  // Towards a point ahead in x: the 0.6 m/s along x goes, the 0.2 m/s along y stays.
  filter.stop_motion_along({0.05, 0.0, 0.0});
  EXPECT_NEAR(filter.velocity_m_s()[0], 0.0, 1e-12);
  EXPECT_NEAR(filter.velocity_m_s()[1], 0.2, 0.01);
  EXPECT_NEAR(filter.velocity_m_s()[2], 0.0, 0.01);
  EXPECT_EQ(filter.position_m(), position);
  // Diagonally, (1, 1, 0) / sqrt 2: of (0, 0.2, 0) the component 0.2 / sqrt 2 along it goes,
  // leaving (-0.1, 0.1, 0).
  filter.stop_motion_along({1.0, 1.0, 0.0});
  EXPECT_NEAR(filter.velocity_m_s()[0], -0.1, 0.005);
  EXPECT_NEAR(filter.velocity_m_s()[1], 0.1, 0.005);
}

TEST(TrackerHandTrack, StartsAfterConsistentDetections) {
  HandTrack track{GridSpec{}};
  const cv::Vec3d hand(0.7, 0.1, 0.1);
  track.step(0, hand, 1.f);
  EXPECT_EQ(track.phase(), HandTrack::Phase::tentative);
  track.step(kFrame_us, hand, 1.f);
  EXPECT_EQ(track.phase(), HandTrack::Phase::tentative);
  track.step(2 * kFrame_us, hand, 1.f);
  EXPECT_TRUE(track.confirmed());
  EXPECT_FLOAT_EQ(track.confidence(), 1.f);
}

TEST(TrackerHandTrack, CoastsThenIsLostAfterTimeout) {
  HandTrack track{GridSpec{}};
  const cv::Vec3d hand(0.7, 0.1, 0.1);
  std::int64_t t = 0;
  for (int k = 0; k < 5; ++k, t += kFrame_us) track.step(t, hand, 1.f);
  ASSERT_TRUE(track.confirmed());
  const std::int64_t last_seen = t - kFrame_us;
  for (; t <= last_seen + 400000; t += kFrame_us) track.step(t, std::nullopt, 0.f);
  EXPECT_TRUE(track.confirmed());  // coasting
  EXPECT_LT(track.confidence(), 0.3f);
  EXPECT_LT(cv::norm(track.position_m() - hand), 0.01);
  for (; t <= last_seen + 600000; t += kFrame_us) track.step(t, std::nullopt, 0.f);
  EXPECT_EQ(track.phase(), HandTrack::Phase::idle);
  EXPECT_FALSE(track.predicted_position_m(t).has_value());
}

TEST(TrackerHandTrack, LostWhenCoastingOutOfTheVolume) {
  HandTrack track{GridSpec{}};
  std::int64_t t = 0;
  // Moving towards the worker at 1 m/s, leaving the volume at y = -0.1.
  for (int k = 0; k < 10; ++k, t += kFrame_us) {
    track.step(t, cv::Vec3d(0.8, 0.05 - k * kFrame_us * 1e-6, 0.1), 1.f);
  }
  ASSERT_TRUE(track.confirmed());
  for (int k = 0; k < 10; ++k, t += kFrame_us) track.step(t, std::nullopt, 0.f);
  EXPECT_EQ(track.phase(), HandTrack::Phase::idle);
}

}  // namespace
}  // namespace handgrid::tracker
