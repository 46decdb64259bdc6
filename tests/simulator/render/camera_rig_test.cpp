// The simulated rig sees what the tracker needs and make_rig honours the placement it is given.
#include "simulator/render/camera_rig.hpp"

#include "algorithms/geometry/camera_model.hpp"
#include "simulator/render/camera_rays.hpp"
#include "simulator/workbench_layout.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace handgrid::sim {
namespace {

std::vector<cv::Vec3d> volume_corners_and_centre(const Box& volume) {
  std::vector<cv::Vec3d> points;
  for (int corner = 0; corner < 8; ++corner) {
    points.emplace_back((corner & 1) ? volume.max_m[0] : volume.min_m[0],
                        (corner & 2) ? volume.max_m[1] : volume.min_m[1],
                        (corner & 4) ? volume.max_m[2] : volume.min_m[2]);
  }
  points.push_back(volume.centre_m());
  return points;
}

void expect_sees_volume(const RigCalibration& rig, const std::string& what) {
  constexpr double kMarginPx = 8.0;
  const WorkbenchLayout layout;
  for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
    for (const cv::Vec3d& point : volume_corners_and_centre(layout.volume)) {
      EXPECT_GT(to_camera(rig.cameras[c], point)[2], 0.1) << what << " cam" << c;
      const cv::Point2d px = project(rig.cameras[c], point);
      EXPECT_GE(px.x, kMarginPx) << what << " cam" << c << " point " << point;
      EXPECT_GE(px.y, kMarginPx) << what << " cam" << c << " point " << point;
      EXPECT_LE(px.x, rig.image_width - 1 - kMarginPx) << what << " cam" << c << " point " << point;
      EXPECT_LE(px.y, rig.image_height - 1 - kMarginPx)
          << what << " cam" << c << " point " << point;
    }
  }
}

TEST(RenderCameraRig, DefaultRigSeesTheWholeVolumeInBothCameras) {
  const RigCalibration rig = make_rig(RigOptions{});
  ASSERT_EQ(rig.cameras.size(), 2u);
  EXPECT_EQ(rig.image_width, 640);
  EXPECT_EQ(rig.image_height, 480);
  expect_sees_volume(rig, "default");
}

TEST(RenderCameraRig, EveryVariantSeesTheWholeVolume) {
  for (int i = 0; i < rig_variant_count(); ++i) {
    expect_sees_volume(make_rig(rig_variant(i)), "variant " + std::to_string(i));
  }
}

TEST(RenderCameraRig, VariantsDifferFromTheDefault) {
  const RigCalibration base = make_rig(rig_variant(0));
  for (int i = 1; i < rig_variant_count(); ++i) {
    const RigCalibration variant = make_rig(rig_variant(i));
    EXPECT_GT(cv::norm(camera_centre_m(variant.cameras[0]) - camera_centre_m(base.cameras[0])),
              0.05)
        << i;
  }
}

TEST(RenderCameraRig, LookAtPointLandsOnThePrincipalPointAndCentreIsWhereAsked) {
  for (int i = 0; i < rig_variant_count(); ++i) {
    const RigOptions options = rig_variant(i);
    const RigCalibration rig = make_rig(options);
    for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
      const CameraCalibration& camera = rig.cameras[c];
      const cv::Point2d px = project(camera, options.cameras[c].look_at_m);
      EXPECT_NEAR(px.x, camera.K(0, 2), 1e-6);
      EXPECT_NEAR(px.y, camera.K(1, 2), 1e-6);
      EXPECT_LT(cv::norm(camera_centre_m(camera) - options.cameras[c].position_m), 1e-9);
      EXPECT_NEAR(cv::determinant(camera.R), 1.0, 1e-9);
      EXPECT_LT(cv::norm(camera.R * camera.R.t() - cv::Matx33d::eye()), 1e-9);
    }
  }
}

TEST(RenderCameraRig, DefaultCamerasFaceTheWorkerAndTheWorkspaceSideOn) {
  const RigCalibration rig = make_rig(RigOptions{});
  // Row 2 of R is the viewing direction, row 1 the image's down direction, in world axes.
  const cv::Vec3d front_view(rig.cameras[0].R(2, 0), rig.cameras[0].R(2, 1),
                             rig.cameras[0].R(2, 2));
  const cv::Vec3d side_view(rig.cameras[1].R(2, 0), rig.cameras[1].R(2, 1), rig.cameras[1].R(2, 2));
  EXPECT_LT(front_view[1], -0.6);
  EXPECT_NEAR(front_view[0], 0.0, 1e-9);
  EXPECT_LT(side_view[0], -0.6);
  EXPECT_NEAR(side_view[1], 0.0, 1e-9);
  for (const CameraCalibration& camera : rig.cameras) {
    EXPECT_LT(camera.R(1, 2), 0.0);  // image y runs down the world z axis
    EXPECT_GT(camera.D[0], -0.2);
    EXPECT_LT(camera.D[0], -0.1);
  }
  // A point higher up the world appears higher in the image.
  const cv::Vec3d low(0.85, 0.15, 0.0), high(0.85, 0.15, 0.2);
  EXPECT_LT(project(rig.cameras[0], high).y, project(rig.cameras[0], low).y);
  EXPECT_LT(project(rig.cameras[1], high).y, project(rig.cameras[1], low).y);
}

TEST(RenderCameraRays, PixelRaysMatchTheCameraModel) {
  const RigCalibration rig = make_rig(RigOptions{});
  for (const CameraCalibration& camera : rig.cameras) {
    const CameraRays rays = make_camera_rays(camera, rig.image_width, rig.image_height);
    for (const cv::Point pixel :
         {cv::Point(0, 0), cv::Point(320, 240), cv::Point(639, 479), cv::Point(600, 30)}) {
      const cv::Vec3d expected = pixel_ray_world(camera, pixel);
      const cv::Vec3d table(rays.direction[static_cast<std::size_t>(pixel.y) * 640 + pixel.x]);
      EXPECT_LT(cv::norm(expected - table), 1e-5) << pixel;
      // Going out along the ray and projecting back lands on the same pixel.
      const cv::Point2d back = project(camera, rays.centre_m + table * 1.5);
      EXPECT_NEAR(back.x, pixel.x, 0.05);
      EXPECT_NEAR(back.y, pixel.y, 0.05);
    }
  }
}

}  // namespace
}  // namespace handgrid::sim
