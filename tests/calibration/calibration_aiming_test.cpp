// The aiming check: visible shares of boxes with hand-computed answers, the simulated rig's view
// of the paper's volume, and the movement check.
#include "algorithms/calibration/aiming.hpp"
#include "simulator/render/camera_rig.hpp"
#include "simulator/workbench_layout.hpp"

#include <gtest/gtest.h>

namespace handgrid::calibration {
namespace {

// At the world origin looking along +z (R = I, t = 0), no distortion, 640x480.
CameraCalibration straight_camera() {
  CameraCalibration camera;
  camera.K = cv::Matx33d(500.0, 0.0, 319.5, 0.0, 500.0, 239.5, 0.0, 0.0, 1.0);
  return camera;
}

TEST(CalibrationAiming, HalfBehindTheCameraIsNotSeen) {
  // z from -1 to 1 in 9 samples: 0.25, 0.5, 0.75 and 1.0 are in front (4 of 9); the box is
  // thin enough in x and y to project inside the image there.
  const WorldBox box{"slab", {-0.01, -0.01, -1.0}, {0.01, 0.01, 1.0}};
  EXPECT_NEAR(visible_share(straight_camera(), {640, 480}, box), 4.0 / 9.0, 1e-12);
}

TEST(CalibrationAiming, OnlyTheRightHalfOfAWideBoxFitsTheImage) {
  // At 1 m the image spans x from -0.639 to +0.641 m (2 px margin: -0.635..0.637). A box from
  // x = 0 to 1.6 m sampled every 0.2 m keeps x = 0, 0.2, 0.4, 0.6: 4 of 9.
  const WorldBox box{"wide", {0.0, 0.0, 1.0}, {1.6, 0.0, 1.0}};
  EXPECT_NEAR(visible_share(straight_camera(), {640, 480}, box), 4.0 / 9.0, 1e-12);
}

TEST(CalibrationAiming, SimulatedRigSeesTheWholeVolumeAndZones) {
  const RigCalibration rig = sim::make_rig({});
  const sim::WorkbenchLayout layout;
  const WorldBox volume{"volume", layout.volume.min_m, layout.volume.max_m};
  const std::vector<WorldBox> zones = {
      {"cube_vendor", layout.cube_vendor_zone.min_m, layout.cube_vendor_zone.max_m},
      {"tower", layout.tower_zone.min_m, layout.tower_zone.max_m}};
  const AimingReport report = check_aiming(rig, volume, zones);
  EXPECT_TRUE(report.good);
  EXPECT_DOUBLE_EQ(report.volume.share_per_camera[0], 1.0);
  EXPECT_DOUBLE_EQ(report.volume.share_per_camera[1], 1.0);
}

TEST(CalibrationAiming, ACameraTurnedAwayIsReported) {
  RigCalibration rig = sim::make_rig({});
  // Turn cam1 half a turn about the vertical through its centre: it now faces the wall.
  const cv::Vec3d centre = camera_centre_m(rig.cameras[1]);
  const cv::Matx33d half_turn(-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0);
  rig.cameras[1].R = rig.cameras[1].R * half_turn;
  rig.cameras[1].t = -(rig.cameras[1].R * centre);
  const sim::WorkbenchLayout layout;
  const AimingReport report =
      check_aiming(rig, {"volume of interest", layout.volume.min_m, layout.volume.max_m}, {});
  EXPECT_FALSE(report.good);
  EXPECT_DOUBLE_EQ(report.volume.share_per_camera[1], 0.0);
  ASSERT_EQ(report.reasons.size(), 1u);
  EXPECT_NE(report.reasons[0].find("cam1 sees 0 %"), std::string::npos);
}

TEST(CalibrationAiming, MovedCameraNoLongerReprojectsTheBoard) {
  const CameraCalibration camera = straight_camera();
  const std::vector<cv::Vec3d> world = {{0.0, 0.0, 1.0}, {0.1, 0.0, 1.0}, {0.0, 0.1, 1.0}};
  std::vector<cv::Point2f> seen;
  for (const cv::Vec3d& p : world) seen.push_back(cv::Point2f(project(camera, p)));
  const MovementCheck still = check_movement(camera, world, seen);
  EXPECT_LT(still.rms_px, 1e-3);
  EXPECT_FALSE(still.moved);
  // The camera slid 1 cm to the right: at 1 m everything appears 5 px further left.
  for (cv::Point2f& p : seen) p.x -= 5.0f;
  const MovementCheck slid = check_movement(camera, world, seen);
  EXPECT_NEAR(slid.rms_px, 5.0, 1e-3);
  EXPECT_TRUE(slid.moved);
}

}  // namespace
}  // namespace handgrid::calibration
