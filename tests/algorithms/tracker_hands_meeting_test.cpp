// Two hands that meet or pass on synthetic cubes: identities are kept, a hand that stops beside
// the other stops where it is, and hands that pass each other apart swap sides, not names.
#include "algorithms/tracker/hand_tracker.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace handgrid::tracker {
namespace {

constexpr std::int64_t kFrame_us = 16667;
constexpr double kFrame_s = 1.0 / 60.0;

// The synthetic cube's centre is its truth, so no skin-to-palm offset applies.
TrackerConfig cube_config() {
  TrackerConfig config;
  config.palm_offset_m = {0.0, 0.0, 0.0};
  config.refinement.distal_edge_to_palm_m = test::kCubeDistalEdge_m;
  config.palm_outward_offset_m = 0.0;
  return config;
}

// The pairing of estimates with truths is crossed when the crossed one is shorter in summed
// distance (the swap measure of docs/accuracy.md).
bool crossed(const TrackedHands& hands, const cv::Vec3d& left_m, const cv::Vec3d& right_m) {
  return cv::norm(hands.left.position_m - right_m) + cv::norm(hands.right.position_m - left_m) <
         cv::norm(hands.left.position_m - left_m) + cv::norm(hands.right.position_m - right_m);
}

// A hand moving at `velocity_x_m_s` along x for `approach_frames`, then stopping dead, as hands
// meeting at the tower do.
cv::Vec3d meeting_position(const cv::Vec3d& start_m, double velocity_x_m_s, int frame,
                           int approach_frames) {
  const int moving = std::min(frame, approach_frames);
  return start_m + cv::Vec3d(velocity_x_m_s * kFrame_s * moving, 0.0, 0.0);
}

TEST(TrackerHandsMeeting, HandsArrivingFastStopSixCentimetresApartAndKeepTheirNames) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  // 12 frames at 1.5 m/s, 0.025 m per frame: 0.30 m each, from 0.66 m apart to 0.06 m
  // (centres), the right hand 3 cm higher, as a hand placing a cube on a tower the other holds;
  // between them, on the desk, a skin-coloured block (the tower's wooden cubes).
  const cv::Vec3d left_start_m{0.50, 0.17, 0.05}, right_start_m{1.16, 0.17, 0.08};
  const cv::Vec3d tower_m{0.82, 0.17, 0.025};
  const int approach_frames = 12;
  for (int k = 0; k < 80; ++k) {
    const cv::Vec3d left_m = meeting_position(left_start_m, 1.5, k, approach_frames);
    const cv::Vec3d right_m = meeting_position(right_start_m, -1.5, k, approach_frames);
    const TrackedHands hands =
        tracker.update(test::render_rig_cubes(rig, {left_m, right_m, tower_m}), k * kFrame_us);
    if (k < 5) continue;
    ASSERT_TRUE(hands.left.valid) << "frame " << k;
    ASSERT_TRUE(hands.right.valid) << "frame " << k;
    EXPECT_FALSE(crossed(hands, left_m, right_m)) << "frame " << k;
    // Half a second after they stopped, both are where they stopped.
    if (k < approach_frames + 30) continue;
    EXPECT_LT(cv::norm(hands.left.position_m - left_m), 0.02)
        << "frame " << k << " left at " << hands.left.position_m;
    EXPECT_LT(cv::norm(hands.right.position_m - right_m), 0.02)
        << "frame " << k << " right at " << hands.right.position_m;
  }
}

TEST(TrackerHandsMeeting, AStillHandStaysStillWhileTheOtherArrivesBesideIt) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  // The left hand holds still at the tower; the right one arrives at 1.5 m/s and stops 6 cm
  // from it.
  const cv::Vec3d left_m{0.79, 0.17, 0.05}, right_start_m{1.20, 0.17, 0.05};
  const int approach_frames = 14;  // 0.35 m: stops at x = 0.85
  for (int k = 0; k < 80; ++k) {
    const cv::Vec3d right_m = meeting_position(right_start_m, -1.5, k, approach_frames);
    const TrackedHands hands =
        tracker.update(test::render_rig_cubes(rig, {left_m, right_m}), k * kFrame_us);
    if (k < 5) continue;
    ASSERT_TRUE(hands.left.valid) << "frame " << k;
    ASSERT_TRUE(hands.right.valid) << "frame " << k;
    EXPECT_FALSE(crossed(hands, left_m, right_m)) << "frame " << k;
    EXPECT_LT(cv::norm(hands.left.position_m - left_m), 0.015)
        << "frame " << k << " still left hand at " << hands.left.position_m;
    if (k < approach_frames + 30) continue;
    EXPECT_LT(cv::norm(hands.right.position_m - right_m), 0.02)
        << "frame " << k << " right at " << hands.right.position_m;
  }
}

TEST(TrackerHandsMeeting, HandsPassingAtDifferentHeightsSwapSidesNotNames) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  // The left hand passes under the right one, 0.18 m lower, at 0.45 m/s each: the hands trade
  // places in x in one second and never come within 0.15 m of each other.
  const cv::Vec3d left_start_m{0.62, 0.15, 0.05}, right_start_m{1.08, 0.15, 0.23};
  for (int k = 0; k < 90; ++k) {
    const double moved_m = 0.45 * kFrame_s * std::min(k, 60);
    const cv::Vec3d left_m = left_start_m + cv::Vec3d(moved_m, 0.0, 0.0);
    const cv::Vec3d right_m = right_start_m - cv::Vec3d(moved_m, 0.0, 0.0);
    const TrackedHands hands =
        tracker.update(test::render_rig_cubes(rig, {left_m, right_m}), k * kFrame_us);
    if (k < 5) continue;
    ASSERT_TRUE(hands.left.valid) << "frame " << k;
    ASSERT_TRUE(hands.right.valid) << "frame " << k;
    EXPECT_LT(cv::norm(hands.left.position_m - left_m), 0.03)
        << "frame " << k << " left at " << hands.left.position_m;
    EXPECT_LT(cv::norm(hands.right.position_m - right_m), 0.03)
        << "frame " << k << " right at " << hands.right.position_m;
  }
}

TEST(TrackerHandsMeeting, AHandThatLeavesFasterThanItsSearchIsFoundAgain) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  // The hands meet 6 cm apart as in the first test, the left one holding a skin-coloured block
  // (the tower) on the desk; then the left hand is gone from the tower in one frame, 0.37 m away
  // towards the worker's left, beyond the 6 cm the refinement searches around its prediction. The
  // left track stays on the block beside the right track, and the left hand is a cluster 0.37 m
  // from both.
  const cv::Vec3d left_start_m{0.50, 0.17, 0.05}, right_start_m{1.16, 0.17, 0.08};
  const cv::Vec3d tower_m{0.79, 0.17, 0.025};
  const cv::Vec3d left_gone_m{0.45, 0.05, 0.08};
  const int approach_frames = 12, leave_frame = 50;
  // The left track coasts out of its gate for the loss timeout (0.5 s, 30 frames) and needs 3
  // detections to be reported again: 40 frames after leaving it must be on the left hand.
  const int found_frame = leave_frame + 40;
  for (int k = 0; k < found_frame + 30; ++k) {
    const cv::Vec3d left_m =
        k < leave_frame ? meeting_position(left_start_m, 1.5, k, approach_frames) : left_gone_m;
    const cv::Vec3d right_m = meeting_position(right_start_m, -1.5, k, approach_frames);
    const TrackedHands hands =
        tracker.update(test::render_rig_cubes(rig, {left_m, right_m, tower_m}), k * kFrame_us);
    if (k < found_frame) continue;
    ASSERT_TRUE(hands.left.valid) << "frame " << k;
    ASSERT_TRUE(hands.right.valid) << "frame " << k;
    EXPECT_LT(cv::norm(hands.left.position_m - left_m), 0.03)
        << "frame " << k << " left at " << hands.left.position_m;
    EXPECT_LT(cv::norm(hands.right.position_m - right_m), 0.03)
        << "frame " << k << " right at " << hands.right.position_m;
    EXPECT_FALSE(crossed(hands, left_m, right_m)) << "frame " << k;
  }
}

TEST(TrackerHandsMeeting, TouchingHandsKeepTheirNamesWhenOneLeaves) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  // rec41's meeting (docs/accuracy.md, Long recordings): the left hand holds the tower, the right
  // one arrives at 1 m/s and stops with its palm centre 3 cm further in x and 3.5 cm higher, the
  // cubes touching, its fingers (a second cube) reaching forward past the left hand; the left
  // refinement slides forward onto them and the two tracks end up one behind the other. Then
  // the left hand leaves towards the worker's left. Without the dividing plane across the
  // shoulders the right track leaves with it and the left track stays on the right hand (0.39 m
  // from the left hand, 60 frames crossed).
  const cv::Vec3d left_held_m{0.818, 0.161, 0.085}, right_held_m{0.848, 0.170, 0.120};
  const cv::Vec3d fingers_m{-0.025, 0.045, -0.005};
  const cv::Vec3d right_start_m{1.22, 0.25, 0.07}, left_gone_m{0.47, 0.07, 0.10};
  const cv::Vec3d tower_m{0.83, 0.165, 0.03};
  const int arrive_frames = 22, leave_frame = 70, leave_frames = 18, frames = 130;
  for (int k = 0; k < frames; ++k) {
    const double arrived = std::min(1.0, static_cast<double>(k) / arrive_frames);
    const cv::Vec3d right_m = right_start_m + arrived * (right_held_m - right_start_m);
    const double gone = std::clamp(static_cast<double>(k - leave_frame) / leave_frames, 0.0, 1.0);
    const cv::Vec3d left_m = left_held_m + gone * (left_gone_m - left_held_m);
    const TrackedHands hands =
        tracker.update(test::render_rig_cubes(rig, {left_m, right_m, right_m + fingers_m, tower_m}),
                       k * kFrame_us);
    if (k < 5) continue;
    ASSERT_TRUE(hands.left.valid) << "frame " << k;
    ASSERT_TRUE(hands.right.valid) << "frame " << k;
    EXPECT_FALSE(crossed(hands, left_m, right_m)) << "frame " << k;
    // Once the left hand is gone and the tracks caught up, each is on its own hand; the right
    // hand is two cubes 5 cm apart, palm and fingers, and the cube model fits between them.
    if (k < leave_frame + leave_frames + 10) continue;
    EXPECT_LT(cv::norm(hands.left.position_m - left_m), 0.03)
        << "frame " << k << " left at " << hands.left.position_m;
    EXPECT_LT(cv::norm(hands.right.position_m - (right_m + 0.5 * fingers_m)), 0.03)
        << "frame " << k << " right at " << hands.right.position_m;
  }
}

// Hand-sized cubes at `cubes_m` and thinner ones (a wrist and forearm) at `thin_m`.
std::vector<cv::Mat> render_with_forearm(const RigCalibration& rig,
                                         const std::vector<cv::Vec3d>& cubes_m,
                                         const std::vector<cv::Vec3d>& thin_m) {
  const cv::Size image_px(rig.image_width, rig.image_height);
  std::vector<cv::Mat> images;
  for (const CameraCalibration& camera : rig.cameras) {
    cv::Mat image = test::render_cubes(camera, image_px, cubes_m, 0.05);
    const cv::Mat thin = test::render_cubes(camera, image_px, thin_m, 0.025);
    cv::Mat skin;
    cv::inRange(thin, test::kSkinBgr, test::kSkinBgr, skin);
    thin.copyTo(image, skin);
    images.push_back(image);
  }
  return images;
}

TEST(TrackerHandsMeeting, TheElbowEndOfABareForearmIsNoHandNeitherTrackFollows) {
  const RigCalibration rig = test::front_and_side_rig();
  // The integer path and the float reference alike.
  for (const bool fixed_point : {true, false}) {
    SCOPED_TRACE(fixed_point ? "integer path" : "float reference");
    TrackerConfig config = cube_config();
    config.fixed_point = fixed_point;
    HandTracker tracker(rig, config, SkinModel::default_model());
    // The hands meet 6 cm apart as in the first test; then the right sleeve is pushed back: a
    // thin bare forearm from the right hand towards the right shoulder and, 0.30-0.45 m from the
    // hand, the thicker elbow, where the split's right cluster peaks, more than unfollowed_hand_m
    // from both tracks. Skin joins it to the right hand: it is that hand's own arm, not a hand
    // neither track follows, and the right track must stay on the hand (n1004's right hand at the
    // tower, docs/accuracy.md).
    const cv::Vec3d left_start_m{0.50, 0.17, 0.05}, right_start_m{1.16, 0.17, 0.08};
    const int approach_frames = 12, bare_frame = 30;
    for (int k = 0; k < 100; ++k) {
      const cv::Vec3d left_m = meeting_position(left_start_m, 1.5, k, approach_frames);
      const cv::Vec3d right_m = meeting_position(right_start_m, -1.5, k, approach_frames);
      std::vector<cv::Vec3d> cubes_m{left_m, right_m}, thin_m;
      if (k >= bare_frame) {
        const cv::Vec3d to_shoulder = cv::normalize(*config.right_shoulder_m - right_m);
        for (int c = 3; c < 30; ++c) thin_m.push_back(right_m + 0.01 * c * to_shoulder);
        for (int c = 30; c <= 45; ++c) cubes_m.push_back(right_m + 0.01 * c * to_shoulder);
      }
      const TrackedHands hands =
          tracker.update(render_with_forearm(rig, cubes_m, thin_m), k * kFrame_us);
      if (k < bare_frame) continue;
      ASSERT_TRUE(hands.left.valid) << "frame " << k;
      ASSERT_TRUE(hands.right.valid) << "frame " << k;
      EXPECT_FALSE(crossed(hands, left_m, right_m)) << "frame " << k;
      EXPECT_LT(cv::norm(hands.left.position_m - left_m), 0.03)
          << "frame " << k << " left at " << hands.left.position_m;
      EXPECT_LT(cv::norm(hands.right.position_m - right_m), 0.03)
          << "frame " << k << " right at " << hands.right.position_m;
    }
  }
}

}  // namespace
}  // namespace handgrid::tracker
