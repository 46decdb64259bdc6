// Along a hand the cube fits a plateau whose centre moves with what lies behind the palm (a bare
// forearm, a sleeve); the skin's distal edge does not. The refinement blends the two.
#include "algorithms/tracker/hand_tracker.hpp"
#include "algorithms/tracker/sub_cell_refinement.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <opencv2/imgproc.hpp>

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

  RefinedHand refine(double weight, double edge_to_palm_m) {
    const TrackerConfig config;
    SubCellRefinementConfig refinement_config = config.refinement;
    refinement_config.distal_edge_weight = weight;
    refinement_config.distal_edge_to_palm_m = edge_to_palm_m;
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

}  // namespace
}  // namespace handgrid::tracker
