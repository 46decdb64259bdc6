// Grid layout, screen rectangles and triangulation against values worked out by hand.
#include "algorithms/geometry/triangulation.hpp"
#include "algorithms/tracker/grid_spec.hpp"
#include "algorithms/tracker/screen_rectangles.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <gtest/gtest.h>

namespace handgrid::tracker {
namespace {

// Camera at (0, 0, 1) looking straight down -z: image x = world x, image y = world -y,
// depth = 1 - z. f = 500 px, principal point (320, 240), 640x480, no distortion.
RigCalibration downward_rig() {
  CameraCalibration camera;
  camera.K = cv::Matx33d(500, 0, 320, 0, 500, 240, 0, 0, 1);
  camera.R = cv::Matx33d(1, 0, 0, 0, -1, 0, 0, 0, -1);
  camera.t = cv::Vec3d(0, 0, 1);
  RigCalibration rig;
  rig.cameras.push_back(camera);
  return rig;
}

// One cell of side 0.1 m (hand cube 0.1 m) centred on `centre_m`.
GridSpec single_cell(const cv::Vec3d& centre_m) {
  GridSpec grid;
  grid.origin_m = centre_m - cv::Vec3d::all(0.05);
  grid.size_m = cv::Vec3d::all(0.1);
  grid.step_m = 0.1;
  grid.hand_cube_m = 0.1;
  return grid;
}

void expect_rectangle(const ScreenRectangle& r, int x0, int y0, int x1, int y1) {
  EXPECT_EQ(r.x0, x0);
  EXPECT_EQ(r.y0, y0);
  EXPECT_EQ(r.x1, x1);
  EXPECT_EQ(r.y1, y1);
  EXPECT_EQ(r.area_px, (x1 - x0) * (y1 - y0));
}

// The paper quotes 1694 locations (22 x 11 x 7) for this volume, but 0.5 m / 0.05 m = 10 and
// 0.3 m / 0.05 m = 6 cells: its y and z counts include both end points while its x count does
// not. The grid keeps cells that tile the volume of formats.md exactly: 22 x 10 x 6 = 1320.
TEST(TrackerGridSpec, PaperVolumeHas22By10By6Cells) {
  const GridSpec grid;
  EXPECT_EQ(grid.cells_per_axis(), cv::Vec3i(22, 10, 6));
  EXPECT_EQ(grid.cell_count(), 1320);
  EXPECT_EQ(grid.cell_index(21, 9, 5), 1319);
  EXPECT_EQ(grid.cell_coordinates(grid.cell_index(3, 4, 5)), cv::Vec3i(3, 4, 5));
  const cv::Vec3d first = grid.cell_centre_m(0);
  EXPECT_NEAR(first[0], 0.325, 1e-12);
  EXPECT_NEAR(first[1], -0.075, 1e-12);
  EXPECT_NEAR(first[2], 0.025, 1e-12);
  const cv::Vec3d last = grid.cell_centre_m(1319);
  EXPECT_NEAR(last[0], 1.375, 1e-12);
  EXPECT_NEAR(last[1], 0.375, 1e-12);
  EXPECT_NEAR(last[2], 0.275, 1e-12);
  // A step that does not divide the size rounds to the nearest count.
  GridSpec coarse;
  coarse.step_m = 0.11;
  EXPECT_EQ(coarse.cells_per_axis(), cv::Vec3i(10, 5, 3));
  EXPECT_TRUE(grid.contains({0.85, 0.15, 0.1}));
  EXPECT_FALSE(grid.contains({0.85, 0.45, 0.1}));
}

TEST(TrackerScreenRectangles, SingleCellCubeProjectsToHandComputedRectangle) {
  // Cube x, y in 0.05..0.15, z 0.45..0.55, so depths 0.45..0.55.
  // u: 320 + 500 * 0.05 / 0.55 = 365.45 .. 320 + 500 * 0.15 / 0.45 = 486.67
  // v: 240 - 500 * 0.15 / 0.45 = 73.33 .. 240 - 500 * 0.05 / 0.55 = 194.55
  // Pixels more than half inside: x 366..486, y 74..194.
  const auto level0 = ScreenRectangles::build(downward_rig(), single_cell({0.1, 0.1, 0.5}), 0);
  ASSERT_EQ(level0.cell_count(), 1);
  ASSERT_EQ(level0.camera_count(), 1);
  expect_rectangle(level0.at(0, 0), 366, 74, 487, 195);

  // Level 1 (320x240): u' = (u + 0.5) / 2 - 0.5 gives 182.48 .. 243.08, v' 36.42 .. 97.02.
  const auto level1 = ScreenRectangles::build(downward_rig(), single_cell({0.1, 0.1, 0.5}), 1);
  EXPECT_EQ(level1.image_size_px(), cv::Size(320, 240));
  expect_rectangle(level1.at(0, 0), 183, 37, 244, 98);
}

TEST(TrackerScreenRectangles, CellBehindCameraIsInvisible) {
  const auto behind = ScreenRectangles::build(downward_rig(), single_cell({0.1, 0.1, 1.2}), 0);
  EXPECT_FALSE(behind.at(0, 0).visible());
  // Straddling the camera plane (z 0.95..1.05): some corners are behind.
  const auto straddling = ScreenRectangles::build(downward_rig(), single_cell({0.0, 0.0, 1.0}), 0);
  EXPECT_FALSE(straddling.at(0, 0).visible());
}

TEST(TrackerScreenRectangles, PartlyOutsideCellIsTruncated) {
  // x 0.3..0.4: u 320 + 500 * 0.3 / 0.55 = 592.73 .. 320 + 500 * 0.4 / 0.45 = 764.44 -> 593..639.
  // y -0.05..0.05: v 240 - 55.56 = 184.44 .. 295.56 -> 185..295.
  const auto r = ScreenRectangles::build(downward_rig(), single_cell({0.35, 0.0, 0.5}), 0);
  expect_rectangle(r.at(0, 0), 593, 185, 640, 296);
}

TEST(TrackerScreenRectangles, CellFullyOutsideImageIsInvisible) {
  // x 0.55..0.65: u starts at 320 + 500 * 0.55 / 0.55 = 820 > 640.
  const auto r = ScreenRectangles::build(downward_rig(), single_cell({0.6, 0.0, 0.5}), 0);
  EXPECT_FALSE(r.at(0, 0).visible());
}

TEST(TrackerScreenRectangles, PaperVolumeVisibleInBothSyntheticCameras) {
  const RigCalibration rig = test::front_and_side_rig();
  const auto rectangles = ScreenRectangles::build(rig, GridSpec{}, 1);
  int visible_in_both = 0;
  for (int cell = 0; cell < rectangles.cell_count(); ++cell) {
    visible_in_both += rectangles.at(0, cell).visible() && rectangles.at(1, cell).visible();
  }
  EXPECT_EQ(visible_in_both, rectangles.cell_count());
}

TEST(TrackerTriangulation, RecoversPointFromTwoDistortedViews) {
  RigCalibration rig = test::front_and_side_rig();
  rig.cameras[0].D = cv::Vec<double, 5>(-0.2, 0.05, 0.001, -0.001, 0.0);
  rig.cameras[1].D = cv::Vec<double, 5>(0.1, -0.02, 0.0, 0.002, 0.0);
  const cv::Vec3d truth(0.71, 0.23, 0.12);
  const std::vector<cv::Point2d> pixels{project(rig.cameras[0], truth),
                                        project(rig.cameras[1], truth)};
  const auto point = triangulate_point(rig.cameras, pixels);
  ASSERT_TRUE(point.has_value());
  EXPECT_LT(cv::norm(*point - truth), 1e-6);
}

TEST(TrackerTriangulation, NeedsTwoViews) {
  const RigCalibration rig = test::front_and_side_rig();
  EXPECT_FALSE(triangulate_point({rig.cameras[0]}, {cv::Point2d(320, 240)}).has_value());
  EXPECT_THROW(triangulate_point(rig.cameras, {cv::Point2d(320, 240)}), std::invalid_argument);
}

}  // namespace
}  // namespace handgrid::tracker
