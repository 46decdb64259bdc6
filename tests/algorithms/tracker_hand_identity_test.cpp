// Identity rules of the tracker on synthetic cubes: a lone hand is not tracked twice, and two
// hands that come within a few centimetres stay two.
#include "algorithms/tracker/hand_tracker.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <gtest/gtest.h>

namespace handgrid::tracker {
namespace {

constexpr std::int64_t kFrame_us = 16667;

// The synthetic cube's centre is its truth, so no skin-to-palm offset applies.
TrackerConfig cube_config() {
  TrackerConfig config;
  config.palm_offset_m = {0.0, 0.0, 0.0};
  config.refinement.distal_edge_to_palm_m = test::kCubeDistalEdge_m;
  config.palm_outward_offset_m = 0.0;
  return config;
}

TEST(TrackerIdentity, AHandThatLeftDoesNotComeBackOnTheOtherHand) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  const cv::Vec3d left_m{0.62, 0.04, 0.07}, right_m{1.08, 0.21, 0.14};
  std::int64_t t_us = 0;
  for (int k = 0; k < 10; ++k, t_us += kFrame_us)
    tracker.update(test::render_rig_cubes(rig, {left_m, right_m}), t_us);
  // One second with the right hand alone: twice the loss timeout.
  for (int k = 0; k < 60; ++k, t_us += kFrame_us) {
    const TrackedHands hands = tracker.update(test::render_rig_cubes(rig, {right_m}), t_us);
    if (k < 40) continue;
    EXPECT_FALSE(hands.left.valid) << "frame " << k << " left at " << hands.left.position_m;
    ASSERT_TRUE(hands.right.valid);
    EXPECT_LT(cv::norm(hands.right.position_m - right_m), 0.02);
  }
}

TEST(TrackerIdentity, HandsSixCentimetresApartStayTwo) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  // The hands meet at the tower: from 0.30 m apart to 0.06 m in one second, then hold.
  for (int k = 0; k < 90; ++k) {
    const double approach = std::min(1.0, k / 60.0);
    const cv::Vec3d left_m{0.70 + 0.12 * approach, 0.15, 0.06};
    const cv::Vec3d right_m{1.00 - 0.12 * approach, 0.15, 0.06};
    const TrackedHands hands =
        tracker.update(test::render_rig_cubes(rig, {left_m, right_m}), k * kFrame_us);
    if (k < 70) continue;
    ASSERT_TRUE(hands.left.valid);
    ASSERT_TRUE(hands.right.valid);
    EXPECT_LT(cv::norm(hands.left.position_m - left_m), 0.02) << hands.left.position_m;
    EXPECT_LT(cv::norm(hands.right.position_m - right_m), 0.02) << hands.right.position_m;
  }
}

}  // namespace
}  // namespace handgrid::tracker
