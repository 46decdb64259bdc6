// Tracking accuracy statistics on hand-made sequences whose errors are known exactly.
#include "algorithms/tracker/tracking_accuracy.hpp"

#include <gtest/gtest.h>

namespace handgrid::tracker {
namespace {

const cv::Vec3d kLeft_m{0.6, 0.1, 0.1};
const cv::Vec3d kRight_m{1.1, 0.1, 0.1};

HandPairSample both(const cv::Vec3d& left_estimate_m, const cv::Vec3d& right_estimate_m) {
  return {kLeft_m, kRight_m, left_estimate_m, right_estimate_m};
}

TEST(TrackingAccuracy, ErrorsOfPlusMinusOneCentimetre) {
  TrackingAccuracyAccumulator acc{GridSpec{}};
  // Left x errors +0.01 and -0.01: mean 0, std 0.01, RMSE 0.01. Right: constant +0.02 in z.
  acc.add(both(kLeft_m + cv::Vec3d(0.01, 0, 0), kRight_m + cv::Vec3d(0, 0, 0.02)));
  acc.add(both(kLeft_m - cv::Vec3d(0.01, 0, 0), kRight_m + cv::Vec3d(0, 0, 0.02)));
  const TrackingAccuracy a = acc.result();
  EXPECT_EQ(a.left.frames_in_volume, 2);
  EXPECT_EQ(a.left.frames_valid, 2);
  EXPECT_NEAR(a.left.mean_error_m[0], 0.0, 1e-12);
  EXPECT_NEAR(a.left.error_std_m[0], 0.01, 1e-9);
  EXPECT_NEAR(a.left.rmse_3d_m, 0.01, 1e-9);
  EXPECT_NEAR(a.right.mean_error_m[2], 0.02, 1e-12);
  EXPECT_NEAR(a.right.error_std_m[2], 0.0, 1e-9);
  EXPECT_NEAR(a.right.rmse_3d_m, 0.02, 1e-9);
  EXPECT_NEAR(a.right.max_error_m, 0.02, 1e-12);
  EXPECT_EQ(a.swaps, 0);
}

TEST(TrackingAccuracy, MissedFramesLowerTheValidShare) {
  TrackingAccuracyAccumulator acc{GridSpec{}};
  acc.add(both(kLeft_m, kRight_m));
  acc.add({kLeft_m, kRight_m, std::nullopt, kRight_m});
  acc.add({kLeft_m, kRight_m, std::nullopt, kRight_m});
  acc.add(both(kLeft_m, kRight_m));
  const TrackingAccuracy a = acc.result();
  EXPECT_DOUBLE_EQ(a.left.valid_fraction(), 0.5);
  EXPECT_DOUBLE_EQ(a.right.valid_fraction(), 1.0);
}

TEST(TrackingAccuracy, HandsOutsideTheVolumeAreNotCounted) {
  TrackingAccuracyAccumulator acc{GridSpec{}};
  // y = -0.2 is behind the volume's front face at y = -0.1: the hand rests on the worker's lap.
  acc.add({cv::Vec3d(0.6, -0.2, 0.1), kRight_m, std::nullopt, kRight_m});
  acc.add({std::nullopt, kRight_m, std::nullopt, kRight_m});
  EXPECT_EQ(acc.result().left.frames_in_volume, 0);
  EXPECT_EQ(acc.result().right.frames_in_volume, 2);
}

TEST(TrackingAccuracy, OneSwapEventOverThreeCrossedFrames) {
  TrackingAccuracyAccumulator acc{GridSpec{}};
  acc.add(both(kLeft_m, kRight_m));
  for (int k = 0; k < 3; ++k) acc.add(both(kRight_m, kLeft_m));
  acc.add(both(kLeft_m, kRight_m));
  const TrackingAccuracy a = acc.result();
  EXPECT_EQ(a.swapped_frames, 3);
  EXPECT_EQ(a.swaps, 1);
}

TEST(TrackingAccuracy, ANewRecordingStartsUncrossed) {
  TrackingAccuracyAccumulator acc{GridSpec{}};
  acc.add(both(kRight_m, kLeft_m));
  acc.end_sequence();
  acc.add(both(kRight_m, kLeft_m));
  EXPECT_EQ(acc.result().swaps, 2);
}

}  // namespace
}  // namespace handgrid::tracker
