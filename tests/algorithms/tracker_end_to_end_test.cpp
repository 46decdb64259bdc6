// The whole tracker on synthetic frames: skin-coloured cubes drawn where known 3D hands project
// into a front and a side camera.
#include "algorithms/tracker/hand_tracker.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace handgrid::tracker {
namespace {

constexpr std::int64_t kFrame_us = 16667;

// A synthetic cube's centre is its truth: no skin-to-palm offset applies.
TrackerConfig cube_config() {
  TrackerConfig config;
  config.palm_offset_m = {0.0, 0.0, 0.0};
  config.refinement.distal_edge_to_palm_m = test::kCubeDistalEdge_m;
  config.palm_outward_offset_m = 0.0;
  return config;
}

void expect_hand(const HandEstimate& hand, const cv::Vec3d& truth_m) {
  ASSERT_TRUE(hand.valid);
  EXPECT_LT(cv::norm(hand.position_m - truth_m), 0.02)
      << "estimate " << hand.position_m << " truth " << truth_m;
  EXPECT_GT(hand.confidence, 0.2f);
}

TEST(TrackerEndToEnd, TwoStaticHandsWithinTwoCentimetres) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  const std::vector<cv::Vec3d> truth{{0.62, 0.04, 0.07}, {1.08, 0.21, 0.14}};
  const std::vector<cv::Mat> frames = test::render_rig_cubes(rig, truth);
  TrackedHands hands;
  for (int k = 0; k < 5; ++k) hands = tracker.update(frames, k * kFrame_us);
  expect_hand(hands.left, truth[0]);
  expect_hand(hands.right, truth[1]);
  EXPECT_EQ(tracker.cell_likelihood().size(), 1320u);
}

TEST(TrackerEndToEnd, MovingHandsKeepTheirNames) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  // Both hands move towards the tower at 0.3 m/s, at different heights.
  const int frames = 60;
  for (int k = 0; k < frames; ++k) {
    const double t_s = k * kFrame_us * 1e-6;
    const std::vector<cv::Vec3d> truth{{0.55 + 0.3 * t_s, 0.0 + 0.1 * t_s, 0.06},
                                       {1.15 - 0.3 * t_s, 0.25 - 0.05 * t_s, 0.16}};
    const TrackedHands hands = tracker.update(test::render_rig_cubes(rig, truth), k * kFrame_us);
    if (k < 5) continue;
    expect_hand(hands.left, truth[0]);
    expect_hand(hands.right, truth[1]);
  }
}

TEST(TrackerEndToEnd, EmptySceneHasNoHands) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  TrackedHands hands;
  for (int k = 0; k < 5; ++k)
    hands = tracker.update(test::render_rig_cubes(rig, {}), k * kFrame_us);
  EXPECT_FALSE(hands.left.valid);
  EXPECT_FALSE(hands.right.valid);
}

TEST(TrackerEndToEnd, RejectsWrongFrameSet) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  EXPECT_THROW(tracker.update({cv::Mat(480, 640, CV_8UC3)}, 0), std::invalid_argument);
  // Neither the calibrated size nor that size shrunk by 2^k for k up to the scale level (1).
  EXPECT_THROW(tracker.update({cv::Mat(200, 300, CV_8UC3), cv::Mat(200, 300, CV_8UC3)}, 0),
               std::invalid_argument);
  EXPECT_THROW(tracker.update({cv::Mat(120, 160, CV_8UC3), cv::Mat(120, 160, CV_8UC3)}, 0),
               std::invalid_argument);
  EXPECT_NO_THROW(tracker.update({cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0)),
                                  cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0))},
                                 0));
}

TEST(TrackerEndToEnd, FramePairTimeIsReported) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  const std::vector<cv::Mat> frames =
      test::render_rig_cubes(rig, {{0.62, 0.04, 0.07}, {1.08, 0.21, 0.14}});
  const int pairs = 300;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < pairs; ++k) tracker.update(frames, k * kFrame_us);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
      pairs;
  RecordProperty("ms_per_frame_pair", std::to_string(ms));
  std::printf("tracker: %.3f ms per frame pair (scale level 1)\n", ms);
  SUCCEED();
}

}  // namespace
}  // namespace handgrid::tracker
