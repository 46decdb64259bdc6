// A hand is longer than the hand cube: along it the cube fits equally well over several
// centimetres. The refinement must report the middle of that plateau, wherever it starts.
#include "algorithms/tracker/hand_tracker.hpp"
#include "algorithms/tracker/sub_cell_refinement.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace handgrid::tracker {
namespace {

TEST(TrackerRefinementPlateau, ASkinSlabLongerThanTheCubeGivesItsMiddleFromAnyStart) {
  const RigCalibration rig = test::front_and_side_rig();
  const TrackerConfig config;
  // Cubes every centimetre from y = 0.12 to 0.20 m: cube centres fit the slab fully over 8 cm
  // along y, and its middle is y = 0.16 m.
  const cv::Vec3d middle_m{1.05, 0.16, 0.10};
  std::vector<cv::Vec3d> slab_m;
  for (int k = -4; k <= 4; ++k) slab_m.push_back(middle_m + cv::Vec3d(0.0, 0.01 * k, 0.0));

  HandTracker tracker(rig, config, SkinModel::default_model());
  tracker.update(test::render_rig_cubes(rig, slab_m), 0);
  std::vector<cv::Mat> integrals;
  for (const cv::Mat& mask : tracker.skin_masks()) {
    integrals.emplace_back();
    cv::integral(mask, integrals.back(), CV_32S);
  }

  SubCellRefinement refinement(rig, config.grid, config.scale_level, config.min_cameras_seeing,
                               config.refinement);
  // Predictions up to 3 cm either side of the middle, as a still hand's track wanders.
  for (int k = -3; k <= 3; ++k) {
    const cv::Vec3d start_m = middle_m + cv::Vec3d(0.0, 0.01 * k, 0.0);
    const RefinedHand hand = refinement.refine(start_m, integrals);
    ASSERT_GT(hand.likelihood, 0.5f) << "start " << start_m;
    EXPECT_NEAR(hand.position_m[1], middle_m[1], 0.01) << "start " << start_m;
    EXPECT_NEAR(hand.position_m[0], middle_m[0], 0.01) << "start " << start_m;
    EXPECT_NEAR(hand.position_m[2], middle_m[2], 0.01) << "start " << start_m;
  }
}

}  // namespace
}  // namespace handgrid::tracker
