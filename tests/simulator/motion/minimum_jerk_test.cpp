// Minimum-jerk profiles, curved paths and the movement-time law.
#include "simulator/motion/minimum_jerk.hpp"
#include "simulator/motion/movement_time.hpp"

#include <gtest/gtest.h>

namespace handgrid::sim {
namespace {

TEST(MotionMinimumJerk, RestToRestProfile) {
  EXPECT_DOUBLE_EQ(minimum_jerk(0.0), 0.0);
  EXPECT_DOUBLE_EQ(minimum_jerk(1.0), 1.0);
  EXPECT_DOUBLE_EQ(minimum_jerk(0.5), 0.5);
  EXPECT_DOUBLE_EQ(minimum_jerk(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(minimum_jerk(2.0), 1.0);
  EXPECT_DOUBLE_EQ(minimum_jerk_rate(0.0), 0.0);
  EXPECT_DOUBLE_EQ(minimum_jerk_rate(1.0), 0.0);
  EXPECT_DOUBLE_EQ(minimum_jerk_rate(0.5), 1.875);
  // Acceleration vanishes at the ends too: the rate is flat there.
  EXPECT_NEAR(minimum_jerk_rate(1e-4) / 1e-4, 0.0, 1e-2);
}

TEST(MotionMinimumJerk, DetourPeaksMidwayAndVanishesSmoothlyAtTheEnds) {
  EXPECT_DOUBLE_EQ(detour_weight(0.5), 1.0);
  EXPECT_DOUBLE_EQ(detour_weight(0.0), 0.0);
  EXPECT_DOUBLE_EQ(detour_weight(1.0), 0.0);
  EXPECT_LT(detour_weight(1e-3), 1e-7);
  const CurvedPath path{{0, 0, 0}, {0.4, 0, 0}, {0, 0, 0.05}};
  const cv::Vec3d mid = path_point(path, 0.5);
  EXPECT_NEAR(mid[0], 0.2, 1e-12);
  EXPECT_NEAR(mid[2], 0.05, 1e-12);
  EXPECT_EQ(path_point(path, 1.0), path.to_m);
  EXPECT_NEAR(path_peak_rate_m({{0, 0, 0}, {0.4, 0, 0}, {}}), 1.875 * 0.4, 1e-9);
  // A large detour makes the path faster than the straight line somewhere.
  EXPECT_GT(path_peak_rate_m({{0, 0, 0}, {0.4, 0, 0}, {0, 0, 0.2}}), 1.875 * 0.4);
}

TEST(MotionMovementTime, FartherOrFinerIsSlowerAndSpeedFactorDivides) {
  const double near_s = movement_duration_s(0.1, 0.03, 1.0, 0.0);
  const double far_s = movement_duration_s(0.5, 0.03, 1.0, 0.0);
  const double fine_s = movement_duration_s(0.5, 0.01, 1.0, 0.0);
  EXPECT_LT(near_s, far_s);
  EXPECT_LT(far_s, fine_s);
  EXPECT_NEAR(movement_duration_s(0.5, 0.03, 1.4, 0.0), far_s / 1.4, 1e-12);
  EXPECT_GT(far_s, 0.5);
  EXPECT_LT(far_s, 1.2);
}

TEST(MotionMovementTime, PeakSpeedIsCapped) {
  const MovementTimeLaw law;
  const double rate_m = 1.875 * 0.6;
  const double duration_s = movement_duration_s(0.6, 0.05, 10.0, rate_m, law);
  EXPECT_NEAR(rate_m / duration_s, law.max_peak_speed_m_s, 1e-9);
}

}  // namespace
}  // namespace handgrid::sim
