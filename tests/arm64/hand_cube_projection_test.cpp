// The sub-cell refinement's cube projection (HandCubeProjection) held bit for bit to its
// definition, project_hand_cube: on random centres in and far around the volume of interest,
// behind and just in front of the camera plane, with and without lens distortion, at every
// scale level the tracker uses. In the aarch64 build this runs under qemu-aarch64, where the
// compiler fuses multiply-adds, so it also checks that both fuse the same way.
#include "algorithms/tracker/screen_rectangles.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace handgrid::tracker {
namespace {

void expect_same(const std::optional<ScreenRectangle>& fast,
                 const std::optional<ScreenRectangle>& definition, const std::string& what) {
  ASSERT_EQ(fast.has_value(), definition.has_value()) << what;
  if (!fast) return;
  EXPECT_EQ(fast->x0, definition->x0) << what;
  EXPECT_EQ(fast->y0, definition->y0) << what;
  EXPECT_EQ(fast->x1, definition->x1) << what;
  EXPECT_EQ(fast->y1, definition->y1) << what;
  EXPECT_EQ(fast->area_px, definition->area_px) << what;
}

// The test rig with strong barrel distortion, tangential terms and a skewed pixel grid, so that
// every term of the projection matters.
RigCalibration distorted_rig() {
  RigCalibration rig = test::front_and_side_rig();
  rig.cameras[0].D = {-0.31, 0.12, 0.0013, -0.0008, -0.021};
  rig.cameras[1].D = {0.08, -0.05, -0.0021, 0.0017, 0.004};
  rig.cameras[0].K(0, 1) = 0.7;
  return rig;
}

TEST(HandCubeProjection, EqualsProjectHandCubeOnRandomCentres) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> x(-0.5, 2.5), y(-0.8, 2.0), z(-0.4, 1.2);
  std::uniform_real_distribution<double> side(0.01, 0.12);
  int visible = 0, invisible = 0;
  for (const RigCalibration& rig : {test::front_and_side_rig(), distorted_rig()}) {
    const cv::Size full(rig.image_width, rig.image_height);
    for (const CameraCalibration& camera : rig.cameras) {
      for (int level = 0; level <= 2; ++level) {
        for (const double side_m : {0.05, side(rng)}) {
          const HandCubeProjection projection(camera, side_m, full, level);
          for (int n = 0; n < 4000; ++n) {
            const cv::Vec3d centre(x(rng), y(rng), z(rng));
            const auto definition = project_hand_cube(camera, centre, side_m, full, level);
            expect_same(projection(centre), definition,
                        "level " + std::to_string(level) + ", centre " + std::to_string(n));
            ++(definition ? visible : invisible);
          }
        }
      }
    }
  }
  // Both outcomes were compared many times.
  EXPECT_GT(visible, 10000);
  EXPECT_GT(invisible, 1000);
}

TEST(HandCubeProjection, EqualsProjectHandCubeAtTheCameraPlane) {
  // Corners a hair either side of the minimum depth, and boxes clipped at the image edges.
  const RigCalibration rig = distorted_rig();
  const cv::Size full(rig.image_width, rig.image_height);
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> depth(-0.01, 0.2), lateral(-0.3, 0.3);
  for (const CameraCalibration& camera : rig.cameras) {
    const HandCubeProjection projection(camera, 0.05, full, 1);
    for (int n = 0; n < 4000; ++n) {
      // A centre given in camera coordinates, taken back to the world.
      const cv::Vec3d in_camera(lateral(rng), lateral(rng), depth(rng));
      const cv::Vec3d centre = camera.R.t() * (in_camera - camera.t);
      expect_same(projection(centre), project_hand_cube(camera, centre, 0.05, full, 1),
                  "centre " + std::to_string(n));
    }
  }
}

}  // namespace
}  // namespace handgrid::tracker
