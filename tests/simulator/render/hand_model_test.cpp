// Hand geometry follows the HandState: palm where asked, grasp curls, pinch closes thumb on index.
#include "simulator/render/hand_model.hpp"

#include "simulator/render/limb_ik.hpp"

#include <gtest/gtest.h>

namespace handgrid::sim {
namespace {

HandState hand_at(const cv::Vec3d& palm_m, double grasp, double pinch) {
  HandState hand;
  hand.palm_m = palm_m;
  hand.grasp = grasp;
  hand.pinch = pinch;
  hand.pitch_rad = 0.0;
  return hand;
}

double fingertip_to_palm_m(const HandPose& pose) {
  double sum = 0.0;
  for (const auto& finger : pose.fingers_m) sum += cv::norm(finger[3] - pose.palm_m);
  return sum / 4.0;
}

TEST(RenderHandModel, AxesFollowYawAndPitch) {
  HandState hand;
  hand.yaw_rad = 0.0;
  hand.pitch_rad = 0.0;
  HandAxes axes = hand_axes(hand);
  EXPECT_LT(cv::norm(axes.forward - cv::Vec3d(0, 1, 0)), 1e-12);
  EXPECT_LT(cv::norm(axes.back - cv::Vec3d(0, 0, 1)), 1e-12);
  hand.pitch_rad = -0.4;
  axes = hand_axes(hand);
  EXPECT_LT(axes.forward[2], -0.3);
  hand.yaw_rad = 1.5707963;
  hand.pitch_rad = 0.0;
  axes = hand_axes(hand);
  EXPECT_LT(cv::norm(axes.forward - cv::Vec3d(-1, 0, 0)), 1e-6);
}

TEST(RenderHandModel, GraspCurlsTheFingersTowardThePalm) {
  const cv::Vec3d palm(0.8, 0.1, 0.1);
  const HandPose open = hand_pose(hand_at(palm, 0.0, 0.0), Handedness::right);
  const HandPose fist = hand_pose(hand_at(palm, 1.0, 0.0), Handedness::right);
  EXPECT_LT(cv::norm(open.palm_m - palm), 1e-12);
  EXPECT_GT(fingertip_to_palm_m(open), 0.12);
  EXPECT_LT(fingertip_to_palm_m(fist), 0.06);
}

TEST(RenderHandModel, PinchBringsTheThumbTipToTheIndexTip) {
  const cv::Vec3d palm(0.8, 0.1, 0.1);
  const HandPose open = hand_pose(hand_at(palm, 0.0, 1.0), Handedness::left);
  const HandPose pinch = hand_pose(hand_at(palm, 1.0, 1.0), Handedness::left);
  EXPECT_GT(cv::norm(open.thumb_m[3] - open.fingers_m[0][3]), 0.06);
  EXPECT_LT(cv::norm(pinch.thumb_m[3] - pinch.fingers_m[0][3]), 0.025);
}

TEST(RenderHandModel, LeftHandMirrorsTheRight) {
  const HandState hand = hand_at({0.8, 0.1, 0.1}, 0.3, 0.0);
  const HandPose right = hand_pose(hand, Handedness::right);
  const HandPose left = hand_pose(hand, Handedness::left);
  // Palm down, fingers forward: the right thumb points to -x, the left one to +x.
  EXPECT_LT(right.thumb_m[3][0], 0.8 - 0.03);
  EXPECT_GT(left.thumb_m[3][0], 0.8 + 0.03);
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_NEAR(left.fingers_m[i][k][0] - 0.8, -(right.fingers_m[i][k][0] - 0.8), 1e-9);
      EXPECT_NEAR(left.fingers_m[i][k][1], right.fingers_m[i][k][1], 1e-9);
      EXPECT_NEAR(left.fingers_m[i][k][2], right.fingers_m[i][k][2], 1e-9);
    }
  }
}

TEST(RenderHandModel, AddHandLabelsEveryPartAsThatHand) {
  SceneGeometry scene;
  add_hand(hand_pose(hand_at({0.8, 0.1, 0.1}, 0.5, 0.5), Handedness::left), Handedness::left,
           {198, 150, 110}, scene);
  ASSERT_GE(scene.primitives.size(), 18u);
  for (const Primitive& p : scene.primitives) {
    EXPECT_TRUE(p.moving);
    EXPECT_EQ(scene.materials[static_cast<std::size_t>(p.material)].label, PixelLabel::left_hand);
  }
}

TEST(RenderLimbIk, ReachesReachableTargetsAndStopsShortOfOthers) {
  const cv::Vec3d start(0, 0, 0);
  const LimbJoints near = solve_two_segments(start, {0.3, 0.0, 0.0}, 0.25, 0.2, {0, 0, -1});
  EXPECT_LT(cv::norm(near.end_m - cv::Vec3d(0.3, 0, 0)), 1e-9);
  EXPECT_NEAR(cv::norm(near.middle_m - start), 0.25, 1e-9);
  EXPECT_NEAR(cv::norm(near.end_m - near.middle_m), 0.2, 1e-9);
  EXPECT_LT(near.middle_m[2], 0.0);
  const LimbJoints far = solve_two_segments(start, {1.0, 0.0, 0.0}, 0.25, 0.2, {0, 0, -1});
  EXPECT_NEAR(cv::norm(far.end_m - start), 0.45, 1e-3);
}

}  // namespace
}  // namespace handgrid::sim
