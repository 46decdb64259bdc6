// Calibration recovers the simulated workbench's true intrinsics and extrinsics from boards the
// renderer draws in the air and on the desk. Tolerances: focal length within 0.5 %, principal
// point within 3 px, k1 within 0.01; camera position within 5 mm, rotation within 0.3 degrees.
#include "algorithms/calibration/board.hpp"
#include "algorithms/calibration/corner_detection.hpp"
#include "algorithms/calibration/extrinsics.hpp"
#include "algorithms/calibration/intrinsic_session.hpp"
#include "simulator/render/calibration_views.hpp"
#include "simulator/render/camera_rig.hpp"
#include "tests/calibration/desk_pose_checks.hpp"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace handgrid::calibration {
namespace {

// One ray per pixel stair-steps the board's edges enough to bias the focal length by about 0.7 %
// over a dozen views; 2x2 rays per pixel remove that. The desk views need one ray per pixel only.
constexpr int kIntrinsicSupersample = 2;
constexpr int kDeskSupersample = 1;

cv::Mat gray_of(const cv::Mat& bgr) {
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

void expect_intrinsics_recovered(int camera_index) {
  const RigCalibration rig = sim::make_rig({});
  const sim::ChessboardTarget target;  // 9x6, 25 mm
  const sim::CalibrationViewRenderer renderer(
      RigCalibration{rig.image_width, rig.image_height, {rig.cameras[camera_index]}},
      sim::WorkbenchLayout{}, sim::RenderOptions{}, kIntrinsicSupersample);
  const cv::Size size(rig.image_width, rig.image_height);
  sim::AirPoseOptions poses_options;
  poses_options.count = 12;
  poses_options.seed = 3 + camera_index;
  const std::vector<sim::BoardPose> poses =
      sim::air_board_poses(rig.cameras[camera_index], size, target, poses_options);

  IntrinsicSession session({9, 6, 0.025}, size);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    session.offer(renderer.render(0, target, poses[i], static_cast<std::int64_t>(i)),
                  std::to_string(i));
  }
  const IntrinsicReport report = session.finish();
  ASSERT_TRUE(report.fit);
  const CameraCalibration& truth = rig.cameras[camera_index];
  const IntrinsicFit& fit = *report.fit;
  EXPECT_GE(session.accepted_views(), 10);
  EXPECT_LT(fit.rms_px, 0.5);
  EXPECT_NEAR(fit.K(0, 0), truth.K(0, 0), 0.005 * truth.K(0, 0));
  EXPECT_NEAR(fit.K(1, 1), truth.K(1, 1), 0.005 * truth.K(1, 1));
  EXPECT_NEAR(fit.K(0, 2), truth.K(0, 2), 3.0);
  EXPECT_NEAR(fit.K(1, 2), truth.K(1, 2), 3.0);
  EXPECT_NEAR(fit.D[0], truth.D[0], 0.01);
}

TEST(CalibrationSimulated, FrontCameraIntrinsicsRecovered) { expect_intrinsics_recovered(0); }

TEST(CalibrationSimulated, DeskBoardGivesBothCameraPoses) {
  const RigCalibration rig = sim::make_rig({});
  const sim::WorkbenchLayout layout;
  sim::ChessboardTarget target;  // the A3 board for the desk: 9x6, 40 mm
  target.square_m = 0.04;
  const BoardSpec board{9, 6, 0.04};
  const sim::BoardPose truth_pose = sim::desk_board_pose(layout, target);
  const DeskBoardPlacement placement{truth_pose.first_corner_m, 0.0};
  const sim::CalibrationViewRenderer renderer(rig, layout, sim::RenderOptions{}, kDeskSupersample);

  std::vector<CameraPose> poses;
  std::vector<BoardView> views;
  for (int camera = 0; camera < 2; ++camera) {
    const cv::Mat gray = gray_of(renderer.render(camera, target, truth_pose, 100));
    const BoardDetection detection = detect_board(gray, board);
    ASSERT_TRUE(detection.found) << "cam" << camera;
    const std::optional<std::vector<cv::Point2f>> ordered =
        canonical_corner_order(gray, detection.corners, board);
    ASSERT_TRUE(ordered) << "cam" << camera;
    // The canonical first corner is the physical first corner, whichever end OpenCV began at.
    const cv::Point2d first = project(rig.cameras[camera], truth_pose.first_corner_m);
    EXPECT_LT(cv::norm(cv::Point2d((*ordered)[0]) - first), 1.0) << "cam" << camera;

    const CameraPose pose =
        solve_camera_pose(rig.cameras[camera], BoardView{*ordered, {}}, board, placement);
    test::expect_pose_near_truth(pose, rig.cameras[camera], camera);
    poses.push_back(pose);
    views.push_back({*ordered, {}});
  }
  const BoardAgreement agreement =
      test::agreement_of_solved(rig.cameras, poses, views, board, placement);
  EXPECT_EQ(agreement.corners, board.corner_count());
  EXPECT_LT(agreement.mean_error_m, 0.003);
  EXPECT_TRUE(judge_extrinsics(poses, agreement).good);
}

}  // namespace
}  // namespace handgrid::calibration
