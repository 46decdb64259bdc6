// The moved-camera check on the desk board as the simulated workbench renders it: the stored
// calibration agrees with a still camera, not with one turned by a degree, and a view without the
// board is "cannot tell", never "not moved".
#include "algorithms/calibration/board_movement.hpp"
#include "simulator/render/calibration_views.hpp"
#include "simulator/render/camera_rig.hpp"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace handgrid::calibration {
namespace {

struct DeskScene {
  RigCalibration rig = sim::make_rig({});
  sim::WorkbenchLayout layout;
  sim::ChessboardTarget target;
  BoardSpec board{9, 6, 0.04};
  sim::BoardPose pose;

  DeskScene() {
    target.square_m = 0.04;
    pose = sim::desk_board_pose(layout, target);
  }

  cv::Mat gray(int camera) const {
    const sim::CalibrationViewRenderer renderer(rig, layout, sim::RenderOptions{}, 1);
    cv::Mat gray;
    cv::cvtColor(renderer.render(camera, target, pose, 100), gray, cv::COLOR_BGR2GRAY);
    return gray;
  }
};

TEST(BoardMovement, StillCameraAgreesWithItsCalibration) {
  const DeskScene scene;
  const std::optional<MovementCheck> check = check_board_movement(
      scene.rig.cameras[0], scene.gray(0), scene.board, {scene.pose.first_corner_m, 0.0});
  ASSERT_TRUE(check);
  EXPECT_FALSE(check->moved);
  EXPECT_LT(check->rms_px, 1.0);
}

TEST(BoardMovement, TurnedCameraIsReportedMoved) {
  const DeskScene scene;
  // The stored calibration says the camera looks 1 degree further round than it does: at about
  // a metre that shifts the board by some 10 px.
  CameraCalibration stored = scene.rig.cameras[0];
  cv::Matx33d turn;
  cv::Rodrigues(cv::Vec3d(0.0, CV_PI / 180.0, 0.0), turn);
  stored.R = turn * stored.R;
  stored.t = turn * stored.t;
  const std::optional<MovementCheck> check =
      check_board_movement(stored, scene.gray(0), scene.board, {scene.pose.first_corner_m, 0.0});
  ASSERT_TRUE(check);
  EXPECT_TRUE(check->moved);
  EXPECT_GT(check->rms_px, 5.0);
}

TEST(BoardMovement, NoBoardInViewCannotTell) {
  const DeskScene scene;
  const cv::Mat empty(scene.rig.image_height, scene.rig.image_width, CV_8UC1, cv::Scalar(128));
  EXPECT_FALSE(check_board_movement(scene.rig.cameras[0], empty, scene.board,
                                    {scene.pose.first_corner_m, 0.0}));
}

}  // namespace
}  // namespace handgrid::calibration
