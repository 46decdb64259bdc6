// A bare forearm behind a hand: a ridge of skin that fits the hand cube as well as the hand does.
// The tracker must stay on the hand, the end of the ridge away from the shoulder.
#include "algorithms/tracker/hand_tracker.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <gtest/gtest.h>

namespace handgrid::tracker {
namespace {

constexpr std::int64_t kFrame_us = 16667;

TEST(TrackerForearm, AHandAtTheEndOfABareForearmIsNotDraggedTowardsTheElbow) {
  const RigCalibration rig = test::front_and_side_rig();
  TrackerConfig config;
  config.palm_offset_m = {0.0, 0.0, 0.0};  // the cube's centre is the truth
  config.refinement.distal_edge_to_palm_m = test::kCubeDistalEdge_m;
  config.palm_outward_offset_m = 0.0;
  HandTracker tracker(rig, config, SkinModel::default_model());
  const cv::Vec3d hand_m{1.05, 0.20, 0.10};
  // The forearm runs from the hand towards the right shoulder; cubes every centimetre over
  // 0.22 m draw a uniform skin tube as wide as the hand.
  const cv::Vec3d to_shoulder = cv::normalize(*config.right_shoulder_m - hand_m);
  std::vector<cv::Vec3d> arm_m{hand_m};
  for (int k = 1; k <= 22; ++k) arm_m.push_back(hand_m + 0.01 * k * to_shoulder);

  std::int64_t t_us = 0;
  for (int k = 0; k < 10; ++k, t_us += kFrame_us) {
    tracker.update(test::render_rig_cubes(rig, {hand_m}), t_us);
  }
  // The sleeve is pushed back: the forearm appears and stays for one second.
  for (int k = 0; k < 60; ++k, t_us += kFrame_us) {
    const TrackedHands hands = tracker.update(test::render_rig_cubes(rig, arm_m), t_us);
    ASSERT_TRUE(hands.right.valid) << "frame " << k;
    // Anywhere within the last 6 cm of the tube is the hand; the elbow end is 22 cm back.
    EXPECT_LT(cv::norm(hands.right.position_m - hand_m), 0.06)
        << "frame " << k << " at " << hands.right.position_m;
  }
}

}  // namespace
}  // namespace handgrid::tracker
