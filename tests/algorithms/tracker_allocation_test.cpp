// The integer tracker path allocates nothing per frame pair once warmed up: every global
// operator new of this test binary is counted.
#include "algorithms/tracker/hand_tracker.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"
#include "tests/support/counting_new.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace handgrid::tracker {
namespace {

constexpr std::int64_t kFrame_us = 16667;

TEST(TrackerAllocation, NoHeapAllocationPerFramePairAfterWarmUp) {
  const RigCalibration rig = test::front_and_side_rig();
  TrackerConfig config;
  config.fixed_point = true;
  HandTracker tracker(rig, config, SkinModel::default_model());
  // Two frame sets alternate, so the hands move and both tracks run through split, refinement
  // and filtering every frame.
  const std::vector<cv::Mat> a =
      test::render_rig_cubes(rig, {{0.62, 0.04, 0.07}, {1.08, 0.21, 0.14}});
  const std::vector<cv::Mat> b =
      test::render_rig_cubes(rig, {{0.63, 0.05, 0.07}, {1.07, 0.20, 0.14}});
  std::int64_t t_us = 0;
  for (int k = 0; k < 10; ++k, t_us += kFrame_us) tracker.update(k % 2 ? b : a, t_us);
  const long before = handgrid::test::allocations_so_far();
  ASSERT_GT(before, 0) << "the counting operator new is not in use";
  TrackedHands hands;
  for (int k = 0; k < 50; ++k, t_us += kFrame_us) hands = tracker.update(k % 2 ? b : a, t_us);
  const long during = handgrid::test::allocations_so_far() - before;
  EXPECT_TRUE(hands.left.valid);
  EXPECT_TRUE(hands.right.valid);
  EXPECT_EQ(during, 0);
}

TEST(TrackerAllocation, NativeFormatsAllocateNothingAfterWarmUp) {
  const RigCalibration rig = test::front_and_side_rig();
  TrackerConfig config;
  config.fixed_point = true;
  HandTracker tracker(rig, config, SkinModel::default_model());
  std::vector<cv::Mat> i420;
  for (const cv::Mat& bgr : test::render_rig_cubes(rig, {{0.62, 0.04, 0.07}, {1.08, 0.21, 0.14}})) {
    i420.emplace_back();
    cv::cvtColor(bgr, i420.back(), cv::COLOR_BGR2YUV_I420);
  }
  std::int64_t t_us = 0;
  for (int k = 0; k < 10; ++k, t_us += kFrame_us) tracker.update(i420, ImageFormat::i420, t_us);
  const long before = handgrid::test::allocations_so_far();
  TrackedHands hands;
  for (int k = 0; k < 20; ++k, t_us += kFrame_us) {
    hands = tracker.update(i420, ImageFormat::i420, t_us);
  }
  EXPECT_TRUE(hands.left.valid);
  EXPECT_TRUE(hands.right.valid);
  EXPECT_EQ(handgrid::test::allocations_so_far() - before, 0);
}

}  // namespace
}  // namespace handgrid::tracker
