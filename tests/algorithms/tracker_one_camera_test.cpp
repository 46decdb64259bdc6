// The tracker with one camera lost: the likelihood from the camera that remains, the search on a
// held depth plane, and tracks that go on flagged one_camera.
#include "algorithms/tracker/hand_tracker.hpp"
#include "algorithms/tracker/occupancy_likelihood.hpp"
#include "algorithms/tracker/occupancy_likelihood_q16.hpp"
#include "algorithms/tracker/one_camera_search.hpp"
#include "algorithms/tracker/screen_rectangles.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace handgrid::tracker {
namespace {

constexpr std::int64_t kFrame_us = 16667;

// Skin pixels of a 0/255 mask inside a rectangle, counted pixel by pixel.
double counted_fraction(const cv::Mat& mask, const ScreenRectangle& r) {
  int skin = 0;
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) skin += mask.at<std::uint8_t>(y, x) == 255 ? 1 : 0;
  }
  return static_cast<double>(skin) / r.area_px;
}

TEST(TrackerOneCamera, CellLikelihoodIsTheRemainingCamerasSkinFraction) {
  const RigCalibration rig = test::front_and_side_rig();
  const GridSpec grid;
  const ScreenRectangles rectangles = ScreenRectangles::build(rig, grid, 1);
  // Camera 0 sees skin left of column 150 (at the 320x240 level), off the cells' edges, which
  // meet at its centre column 160; camera 1 is absent.
  cv::Mat mask0(240, 320, CV_8U, cv::Scalar(0));
  mask0(cv::Rect(0, 0, 150, 240)).setTo(255);
  const std::vector<cv::Mat> masks{mask0, cv::Mat()};
  OccupancyLikelihood occupancy(2);
  std::vector<float> likelihood;
  occupancy.compute(rectangles, masks, likelihood);
  OccupancyLikelihoodQ16 occupancy_q16(2);
  std::vector<LikelihoodQ16> likelihood_q16;
  occupancy_q16.compute(rectangles, masks, likelihood_q16);
  ASSERT_EQ(likelihood.size(), static_cast<std::size_t>(grid.cell_count()));
  int full = 0, partial = 0;
  for (int cell = 0; cell < grid.cell_count(); ++cell) {
    const ScreenRectangle& r = rectangles.at(0, cell);
    const double expected = r.visible() ? counted_fraction(mask0, r) : 0.0;
    EXPECT_NEAR(likelihood[cell], expected, 1e-6) << "cell " << cell;
    EXPECT_NEAR(likelihood_q16[cell] / 65536.0, expected, 2.0 / 65536) << "cell " << cell;
    full += expected == 1.0;
    partial += expected > 0 && expected < 1;
  }
  // Both kinds of cell occur, so the comparison covers whole and split rectangles.
  EXPECT_GT(full, 0);
  EXPECT_GT(partial, 0);
  // With camera 1 present and seeing no skin, the product is 0 everywhere.
  occupancy.compute(rectangles, {mask0, cv::Mat(240, 320, CV_8U, cv::Scalar(0))}, likelihood);
  for (float l : likelihood) EXPECT_EQ(l, 0.f);
}

// A camera at the world origin looking along +z: camera and world frames coincide, a point at
// depth z appears at (cx + f x / z, cy + f y / z).
RigCalibration axis_camera() {
  RigCalibration rig;
  CameraCalibration camera;
  camera.K = cv::Matx33d(400, 0, 319.5, 0, 400, 239.5, 0, 0, 1);
  rig.cameras.push_back(camera);
  return rig;
}

cv::Mat integral_of_patch(const cv::Rect& patch) {
  cv::Mat mask(480, 640, CV_8U, cv::Scalar(0));
  mask(patch).setTo(255);
  cv::Mat integral;
  cv::integral(mask, integral, CV_32S);
  return integral;
}

TEST(TrackerOneCamera, SearchFindsTheCubeOnTheHeldDepthPlane) {
  // A 0.06 m cube at depth 1 m spans about 24 px; the 40 px skin patch centred on pixel
  // (359.5, 219.5) is 40 px right of and 20 px above the principal point: at depth 1 m its
  // centre is the point (40 / 400, -20 / 400, 1) = (0.1, -0.05, 1.0).
  const RigCalibration rig = axis_camera();
  OneCameraSearch search(rig, 0.06, 0);
  const cv::Mat integral = integral_of_patch(cv::Rect(340, 200, 40, 40));
  // Started 3 cm and 2 cm off, on the right plane.
  OneCameraFix fix = search.search(0, {0.13, -0.03, 1.0}, 1.0, integral, 0.05f);
  ASSERT_TRUE(fix.found);
  EXPECT_NEAR(fix.position_m[0], 0.1, 0.002);
  EXPECT_NEAR(fix.position_m[1], -0.05, 0.002);
  EXPECT_DOUBLE_EQ(fix.position_m[2], 1.0);
  EXPECT_FLOAT_EQ(fix.likelihood, 1.f);
  const cv::Vec3d ray = cv::normalize(cv::Vec3d(0.1, -0.05, 1.0));
  EXPECT_NEAR(fix.ray_m.dot(ray), 1.0, 1e-4);

  // Held at 0.8 m the depth stays 0.8 and the fix stays on the patch's line of sight:
  // (0.1 * 0.8, -0.05 * 0.8, 0.8). The start's own line of sight is followed to that plane.
  fix = search.search(0, {0.09 * 1.25, -0.03 * 1.25, 1.0}, 0.8, integral, 0.05f);
  ASSERT_TRUE(fix.found);
  EXPECT_NEAR(fix.position_m[0], 0.08, 0.002);
  EXPECT_NEAR(fix.position_m[1], -0.04, 0.002);
  EXPECT_DOUBLE_EQ(fix.position_m[2], 0.8);
}

TEST(TrackerOneCamera, SearchFindsNothingWithoutSkin) {
  const RigCalibration rig = axis_camera();
  OneCameraSearch search(rig, 0.06, 0);
  const cv::Mat integral = integral_of_patch(cv::Rect(0, 0, 0, 0));
  EXPECT_FALSE(search.search(0, {0.0, 0.0, 1.0}, 1.0, integral, 0.05f).found);
}

TEST(TrackerOneCamera, DepthUncertaintyGrowsWithTheTimeHeld) {
  OneCameraConfig config;
  config.depth_sigma_m = 0.02;
  config.depth_sigma_growth_m_s = 0.1;
  config.max_depth_sigma_m = 0.3;
  const OneCameraSearch search(axis_camera(), 0.05, 0, config);
  EXPECT_DOUBLE_EQ(search.depth_sigma_m(0.0), 0.02);
  EXPECT_DOUBLE_EQ(search.depth_sigma_m(1.5), 0.17);
  EXPECT_DOUBLE_EQ(search.depth_sigma_m(10.0), 0.3);
}

TrackerConfig cube_config() {
  TrackerConfig config;
  config.palm_offset_m = {0.0, 0.0, 0.0};
  config.refinement.distal_edge_to_palm_m = test::kCubeDistalEdge_m;
  return config;
}

// Camera 0 looks along -y and down; a move along x is across its line of sight, so the depth
// the tracker holds stays the true one and the whole position can be checked.
TEST(TrackerOneCamera, TrackGoesOnFromOneCameraAndIsFlagged) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  const cv::Vec3d start_m{0.70, 0.10, 0.10};
  int k = 0;
  TrackedHands hands;
  for (; k < 10; ++k) hands = tracker.update(test::render_rig_cubes(rig, {start_m}), k * kFrame_us);
  ASSERT_TRUE(hands.left.valid);
  EXPECT_FALSE(hands.left.one_camera);
  EXPECT_DOUBLE_EQ(hands.left.position_sigma_m, 0.015);

  // Camera 1 is lost; the hand moves 0.2 m/s along +x for half a second.
  cv::Vec3d truth_m = start_m;
  for (int n = 1; n <= 30; ++n, ++k) {
    truth_m = start_m + cv::Vec3d(0.2 * n * kFrame_us * 1e-6, 0, 0);
    std::vector<cv::Mat> frames = test::render_rig_cubes(rig, {truth_m});
    frames[1].release();
    hands = tracker.update(frames, k * kFrame_us);
    ASSERT_TRUE(hands.left.valid) << "frame " << n;
    EXPECT_TRUE(hands.left.one_camera);
    EXPECT_GT(hands.left.position_sigma_m, 0.015);
  }
  EXPECT_LT(cv::norm(hands.left.position_m - truth_m), 0.015)
      << "estimate " << hands.left.position_m << " truth " << truth_m;
  EXPECT_FALSE(hands.right.valid);
  // The held depth's uncertainty after 30 frames held: 0.02 + 0.1 m/s * 0.5 s.
  EXPECT_NEAR(hands.left.position_sigma_m, 0.02 + 0.1 * 30 * kFrame_us * 1e-6, 1e-9);

  // Camera 1 is back: two-camera positions, not flagged.
  for (int n = 0; n < 5; ++n, ++k) {
    hands = tracker.update(test::render_rig_cubes(rig, {truth_m}), k * kFrame_us);
  }
  ASSERT_TRUE(hands.left.valid);
  EXPECT_FALSE(hands.left.one_camera);
  EXPECT_LT(cv::norm(hands.left.position_m - truth_m), 0.02);
}

TEST(TrackerOneCamera, NoTrackStartsFromOneCamera) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  TrackedHands hands;
  for (int k = 0; k < 10; ++k) {
    std::vector<cv::Mat> frames = test::render_rig_cubes(rig, {{0.70, 0.10, 0.10}});
    frames[0].release();
    hands = tracker.update(frames, k * kFrame_us);
  }
  EXPECT_FALSE(hands.left.valid);
  EXPECT_FALSE(hands.right.valid);
}

TEST(TrackerOneCamera, RejectsAFrameSetWithoutCameras) {
  const RigCalibration rig = test::front_and_side_rig();
  HandTracker tracker(rig, cube_config(), SkinModel::default_model());
  EXPECT_THROW(tracker.update({cv::Mat(), cv::Mat()}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace handgrid::tracker
