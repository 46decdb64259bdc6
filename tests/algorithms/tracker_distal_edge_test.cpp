// Along a hand the cube fits a plateau whose centre moves with what lies behind the palm (a bare
// forearm, a sleeve); the skin's distal edge does not. The refinement blends the two.
#include "algorithms/tracker/hand_tracker.hpp"
#include "algorithms/tracker/sub_cell_refinement.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>

#include <gtest/gtest.h>

namespace handgrid::tracker {
namespace {

class TrackerDistalEdge : public ::testing::Test {
 protected:
  // Cubes every centimetre from y = 0.12 to 0.20 m: skin from y = 0.095 to 0.225 m, 5 cm wide
  // and high, at x = 1.05 m, z = 0.10 m.
  void SetUp() override {
    std::vector<cv::Vec3d> slab_m;
    for (int k = -4; k <= 4; ++k) slab_m.push_back(middle_m + cv::Vec3d(0.0, 0.01 * k, 0.0));
    HandTracker tracker(rig, TrackerConfig{}, SkinModel::default_model());
    tracker.update(test::render_rig_cubes(rig, slab_m), 0);
    for (const cv::Mat& mask : tracker.skin_masks()) {
      integrals.emplace_back();
      cv::integral(mask, integrals.back(), CV_32S);
    }
  }

  RefinedHand refine(double weight, double edge_to_palm_m, double yaw_rad = 0.3) {
    const TrackerConfig config;
    SubCellRefinementConfig refinement_config = config.refinement;
    refinement_config.distal_edge_weight = weight;
    refinement_config.distal_edge_to_palm_m = edge_to_palm_m;
    refinement_config.distal_edge_yaw_rad = yaw_rad;
    SubCellRefinement refinement(rig, config.grid, config.scale_level, config.min_cameras_seeing,
                                 refinement_config);
    return refinement.refine(middle_m, integrals, std::nullopt, std::nullopt, shoulder_m);
  }

  const RigCalibration rig = test::front_and_side_rig();
  const cv::Vec3d middle_m{1.05, 0.16, 0.10};
  // Straight behind the slab in y and higher: the arm's horizontal direction is +y.
  const cv::Vec3d shoulder_m{1.05, -0.25, 0.35};
  std::vector<cv::Mat> integrals;
};

TEST_F(TrackerDistalEdge, FullWeightPutsTheEstimateTheOffsetBehindWhereTheSkinEnds) {
  // The side camera sees the slab lengthwise: a cube centred at y = c takes (0.25 - c) / 0.05 of
  // its rectangle in skin beyond c = 0.20 m, and the front view, end-on, about 0.95 of it there.
  // The fit falls through 0.3 of its plateau (about 1) at (0.25 - c) / 0.05 * 0.95 = 0.3, c =
  // 0.234 m; 5 cm behind that is y = 0.184 m, whatever the plateau centre was.
  const RefinedHand hand = refine(1.0, 0.05);
  ASSERT_GT(hand.likelihood, 0.5f);
  EXPECT_NEAR(hand.position_m[1], 0.184, 0.01);
  EXPECT_NEAR(hand.position_m[0], middle_m[0], 0.01);
  EXPECT_NEAR(hand.position_m[2], middle_m[2], 0.01);
}

TEST_F(TrackerDistalEdge, PartialWeightMovesThatShareOfTheWayAlongTheArm) {
  const RefinedHand plateau = refine(0.0, 0.05);
  const RefinedHand edge = refine(1.0, 0.05);
  const RefinedHand blend = refine(0.65, 0.05);
  // The edge is scanned from the plateau estimate in all three; only the share moved differs.
  const cv::Vec3d expected_m = 0.35 * plateau.position_m + 0.65 * edge.position_m;
  EXPECT_LT(cv::norm(blend.position_m - expected_m), 0.001) << blend.position_m;
  // Along the horizontal from the shoulder, straight behind in y (to the plateau estimate's
  // x, which is within 0.1 mm of the slab's): x hardly changes, z not at all.
  EXPECT_NEAR(edge.position_m[0], plateau.position_m[0], 1e-4);
  EXPECT_NEAR(edge.position_m[2], plateau.position_m[2], 1e-9);
}

TEST_F(TrackerDistalEdge, WithoutAShoulderTheEdgeIsNotUsed) {
  const TrackerConfig config;
  SubCellRefinement with_edge(rig, config.grid, config.scale_level, config.min_cameras_seeing,
                              config.refinement);
  SubCellRefinementConfig no_edge_config = config.refinement;
  no_edge_config.distal_edge_weight = 0.0;
  SubCellRefinement without_edge(rig, config.grid, config.scale_level, config.min_cameras_seeing,
                                 no_edge_config);
  const RefinedHand a = with_edge.refine(middle_m, integrals);
  const RefinedHand b = without_edge.refine(middle_m, integrals);
  EXPECT_EQ(a.position_m, b.position_m);
}

// A slender slab as long as a hand with its fingers (3 cm cubes every centimetre from 4 cm behind
// to 8 cm ahead of middle_m along `axis`: 15 cm of skin, 3 cm wide and high), turned 0.3 rad
// inward about z (its far end towards -x), as a resting hand turns its fingers towards the
// worker's midline, while the shoulder stays straight behind in y.
class TrackerDistalEdgeTurnedHand : public ::testing::Test {
 protected:
  void SetUp() override {
    std::vector<cv::Vec3d> slab_m;
    for (int k = -4; k <= 8; ++k) slab_m.push_back(middle_m + 0.01 * k * axis);
    std::vector<cv::Mat> frames;
    for (const CameraCalibration& camera : rig.cameras) {
      frames.push_back(
          test::render_cubes(camera, cv::Size(rig.image_width, rig.image_height), slab_m, 0.03));
    }
    HandTracker tracker(rig, TrackerConfig{}, SkinModel::default_model());
    tracker.update(frames, 0);
    for (const cv::Mat& mask : tracker.skin_masks()) {
      integrals.emplace_back();
      cv::integral(mask, integrals.back(), CV_32S);
    }
  }

  RefinedHand refine(double weight, double yaw_rad) {
    const TrackerConfig config;
    SubCellRefinementConfig refinement_config = config.refinement;
    refinement_config.distal_edge_weight = weight;
    refinement_config.distal_edge_to_palm_m = 0.05;
    refinement_config.distal_edge_yaw_rad = yaw_rad;
    SubCellRefinement refinement(rig, config.grid, config.scale_level, config.min_cameras_seeing,
                                 refinement_config);
    return refinement.refine(middle_m, integrals, std::nullopt, std::nullopt, shoulder_m);
  }

  const RigCalibration rig = test::front_and_side_rig();
  const cv::Vec3d middle_m{1.05, 0.16, 0.10};
  const cv::Vec3d axis{-std::sin(0.3), std::cos(0.3), 0.0};
  const cv::Vec3d shoulder_m{1.05, -0.25, 0.35};
  std::vector<cv::Mat> integrals;
};

TEST_F(TrackerDistalEdgeTurnedHand, TheEstimateMovesAlongTheHandNotAlongTheArm) {
  const RefinedHand plateau = refine(0.0, 0.3);
  const RefinedHand edge = refine(1.0, 0.3);
  ASSERT_GT(edge.likelihood, 0.5f);
  const cv::Vec3d moved_m = edge.position_m - plateau.position_m;
  ASSERT_GT(cv::norm(moved_m), 0.005) << moved_m;
  // Parallel to the slab: no component across it. A scan along the arm's line (+y) would move
  // the estimate 0.3 rad off the slab's axis, across it by 0.3 of the distance moved.
  const double across_m = moved_m[0] * axis[1] - moved_m[1] * axis[0];
  EXPECT_LT(std::abs(across_m), 0.001) << moved_m;
  EXPECT_EQ(moved_m[2], 0.0);
}

TEST_F(TrackerDistalEdgeTurnedHand, AlongTheArmTheScanLeavesThroughTheSide) {
  // Scanning along +y from the plateau centre, the cube slides off the turned slab sideways
  // (0.3 m across per metre along: off its 3 cm width after about 5 cm) before the slab's far
  // end, about 8 cm ahead: the hand's own direction is the longer run, and the estimate along the
  // arm's line alone ends further back along the slab.
  const RefinedHand arm_only = refine(1.0, 0.0);
  const RefinedHand turned = refine(1.0, 0.3);
  const double arm_only_along_m = (arm_only.position_m - middle_m).dot(axis);
  const double turned_along_m = (turned.position_m - middle_m).dot(axis);
  EXPECT_GT(turned_along_m, arm_only_along_m + 0.003)
      << arm_only.position_m << " " << turned.position_m;
}

}  // namespace
}  // namespace handgrid::tracker
