// ChArUco boards: the first corner of a board OpenCV prints, and calibration on ChArUco boards the
// simulator renders, to the chessboard's tolerances (focal length within 0.5 %, principal point
// within 3 px; camera position within 5 mm, rotation within 0.3 degrees), including views that
// show only part of the board.
#include "algorithms/calibration/charuco_detection.hpp"
#include "algorithms/calibration/extrinsics.hpp"
#include "algorithms/calibration/intrinsic_session.hpp"
#include "simulator/render/calibration_views.hpp"
#include "simulator/render/camera_rig.hpp"
#include "tests/calibration/desk_pose_checks.hpp"

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <map>

namespace handgrid::calibration {
namespace {

BoardSpec charuco(int squares_x, int squares_y, double square_m, double marker_m, int dictionary) {
  BoardSpec board;
  board.kind = BoardKind::charuco;
  board.inner_cols = squares_x - 1;
  board.inner_rows = squares_y - 1;
  board.square_m = square_m;
  board.marker_m = marker_m;
  board.dictionary = dictionary;
  return board;
}

sim::ChessboardTarget target_of(const BoardSpec& board) {
  sim::ChessboardTarget target;
  target.inner_cols = board.inner_cols;
  target.inner_rows = board.inner_rows;
  target.square_m = board.square_m;
  target.marker_m = board.marker_m;
  target.dictionary = board.dictionary;
  return target;
}

cv::Mat gray_of(const cv::Mat& bgr) {
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

TEST(CalibrationCharuco, DictionariesByName) {
  EXPECT_EQ(charuco_dictionary_from_name("DICT_5X5_100"), cv::aruco::DICT_5X5_100);
  EXPECT_EQ(charuco_dictionary_from_name("4x4_50"), cv::aruco::DICT_4X4_50);
  EXPECT_EQ(charuco_dictionary_from_name("dict_apriltag_36h11"), cv::aruco::DICT_APRILTAG_36h11);
  EXPECT_FALSE(charuco_dictionary_from_name("5x5"));
}

TEST(CalibrationCharuco, FirstCornerIsThePrintsBottomLeftInnerCorner) {
  // OpenCV prints 5x4 squares of 100 px into 500x400 px, pasted at (50, 40): the squares' edges
  // lie between pixels, so the inner corners are at x 149.5..449.5, y 139.5..339.5.
  const BoardSpec board = charuco(5, 4, 0.04, 0.03, cv::aruco::DICT_4X4_50);
  cv::Mat print;
  opencv_charuco_board(board)->draw({500, 400}, print);
  cv::Mat framed(480, 600, CV_8UC1, cv::Scalar(255));
  print.copyTo(framed(cv::Rect(50, 40, 500, 400)));
  const BoardDetection detection = detect_board(framed, board);
  ASSERT_TRUE(detection.found);
  ASSERT_EQ(detection.corners.size(), 12u);
  std::map<int, cv::Point2f> by_id;
  for (std::size_t i = 0; i < detection.corners.size(); ++i) {
    by_id[detection.ids[i]] = detection.corners[i];
  }
  EXPECT_LT(cv::norm(by_id.at(0) - cv::Point2f(149.5f, 339.5f)), 0.5);  // bottom left
  EXPECT_LT(cv::norm(by_id.at(3) - cv::Point2f(449.5f, 339.5f)), 0.5);  // bottom right
  EXPECT_LT(cv::norm(by_id.at(8) - cv::Point2f(149.5f, 139.5f)), 0.5);  // top left
  EXPECT_LT(cv::norm(by_id.at(11) - cv::Point2f(449.5f, 139.5f)), 0.5);
}

// ArUco needs about 3 px per marker cell: 8x6 squares of 30 mm with 22 mm 4x4 markers (6 cells
// with the border) held at 0.4-0.7 m before the 520 px focal length of the simulated cameras.
const BoardSpec kAirBoard = charuco(7, 5, 0.04, 0.024, cv::aruco::DICT_4X4_50);

sim::AirPoseOptions air_poses(int count, std::uint64_t seed) {
  sim::AirPoseOptions options;
  options.count = count;
  options.seed = seed;
  options.near_m = 0.4;
  options.far_m = 0.7;
  return options;
}

// Markers painted over, the corners refine like a chessboard's: within half a pixel of the truth.
TEST(CalibrationCharuco, RenderedCornersLandOnTheTruth) {
  const RigCalibration rig = sim::make_rig({});
  const sim::ChessboardTarget target = target_of(kAirBoard);
  const CameraCalibration& camera = rig.cameras[0];
  const cv::Size size(rig.image_width, rig.image_height);
  const sim::CalibrationViewRenderer renderer(
      RigCalibration{rig.image_width, rig.image_height, {camera}}, sim::WorkbenchLayout{},
      sim::RenderOptions{}, 2);
  const std::vector<sim::BoardPose> poses =
      sim::air_board_poses(camera, size, target, air_poses(12, 11));
  for (std::size_t v = 0; v < poses.size(); ++v) {
    const BoardDetection detection = detect_board(
        gray_of(renderer.render(0, target, poses[v], static_cast<std::int64_t>(v))), kAirBoard);
    const std::vector<cv::Vec3d> truth = sim::chessboard_corners_world_m(target, poses[v]);
    for (std::size_t i = 0; i < detection.corners.size(); ++i) {
      const cv::Point2d expected =
          project(camera, truth[static_cast<std::size_t>(detection.ids[i])]);
      EXPECT_LT(cv::norm(cv::Point2d(detection.corners[i]) - expected), 0.5)
          << "view " << v << " corner " << detection.ids[i];
    }
  }
}

TEST(CalibrationCharuco, IntrinsicsRecoveredFromRenderedBoards) {
  const RigCalibration rig = sim::make_rig({});
  const BoardSpec board = kAirBoard;
  const sim::ChessboardTarget target = target_of(board);
  const CameraCalibration& truth = rig.cameras[0];
  const sim::CalibrationViewRenderer renderer(
      RigCalibration{rig.image_width, rig.image_height, {truth}}, sim::WorkbenchLayout{},
      sim::RenderOptions{}, 2);
  const cv::Size size(rig.image_width, rig.image_height);
  const std::vector<sim::BoardPose> poses =
      sim::air_board_poses(truth, size, target, air_poses(12, 11));
  IntrinsicSession session(board, size);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    session.offer(renderer.render(0, target, poses[i], static_cast<std::int64_t>(i)),
                  std::to_string(i));
  }
  // ArUco cannot decode the markers of one steeply tilted view of the twelve.
  EXPECT_GE(session.accepted_views(), 10);
  const IntrinsicReport report = session.finish();
  ASSERT_TRUE(report.fit);
  const IntrinsicFit& fit = *report.fit;
  EXPECT_LT(fit.rms_px, 0.5);
  EXPECT_NEAR(fit.K(0, 0), truth.K(0, 0), 0.005 * truth.K(0, 0));
  EXPECT_NEAR(fit.K(1, 1), truth.K(1, 1), 0.005 * truth.K(1, 1));
  EXPECT_NEAR(fit.K(0, 2), truth.K(0, 2), 3.0);
  EXPECT_NEAR(fit.K(1, 2), truth.K(1, 2), 3.0);
  EXPECT_NEAR(fit.D[0], truth.D[0], 0.01);
}

TEST(CalibrationCharuco, PartOfTheBoardIsDetectedWithTheRightIds) {
  const RigCalibration rig = sim::make_rig({});
  const BoardSpec board = kAirBoard;
  const sim::ChessboardTarget target = target_of(board);
  const CameraCalibration& camera = rig.cameras[0];
  const cv::Size size(rig.image_width, rig.image_height);
  sim::BoardPose pose = sim::air_board_poses(camera, size, target, air_poses(1, 5)).front();
  // Slide the board along the camera's x axis until its centre reaches the image's right edge.
  const std::vector<cv::Vec3d> corners_m = sim::chessboard_corners_world_m(target, pose);
  const cv::Vec3d centre_c = to_camera(camera, 0.5 * (corners_m.front() + corners_m.back()));
  const double edge_x_m = centre_c[2] * (size.width - camera.K(0, 2)) / camera.K(0, 0);
  const cv::Vec3d camera_x_in_world(camera.R(0, 0), camera.R(0, 1), camera.R(0, 2));
  pose.first_corner_m += camera_x_in_world * (edge_x_m - centre_c[0]);
  const sim::CalibrationViewRenderer renderer(
      RigCalibration{rig.image_width, rig.image_height, {camera}}, sim::WorkbenchLayout{},
      sim::RenderOptions{}, 2);
  const cv::Mat image = renderer.render(0, target, pose, 7);
  const BoardDetection detection = detect_board(gray_of(image), board);
  ASSERT_TRUE(detection.found);
  EXPECT_GE(detection.corners.size(), 8u);
  EXPECT_LT(detection.corners.size(), static_cast<std::size_t>(board.corner_count()));
  const std::vector<cv::Vec3d> truth = sim::chessboard_corners_world_m(target, pose);
  for (std::size_t i = 0; i < detection.corners.size(); ++i) {
    const cv::Point2d expected = project(camera, truth[static_cast<std::size_t>(detection.ids[i])]);
    EXPECT_LT(cv::norm(cv::Point2d(detection.corners[i]) - expected), 0.5)
        << "id " << detection.ids[i];
  }
  IntrinsicSession session(board, size);
  EXPECT_EQ(session.offer(image, "partial").rejection, ViewRejection::none);
}

TEST(CalibrationCharuco, DeskBoardGivesBothCameraPoses) {
  const RigCalibration rig = sim::make_rig({});
  const sim::WorkbenchLayout layout;
  // The front camera sees the desk at a grazing angle from about 1.3 m, squashing the markers:
  // an A2 sheet of 6x5 squares of 70 mm with 52 mm markers leaves about 3 px per marker cell.
  const BoardSpec board = charuco(6, 5, 0.07, 0.052, cv::aruco::DICT_4X4_50);
  const sim::ChessboardTarget target = target_of(board);
  const sim::BoardPose truth_pose = sim::desk_board_pose(layout, target);
  const DeskBoardPlacement placement{truth_pose.first_corner_m, 0.0};
  const sim::CalibrationViewRenderer renderer(rig, layout, sim::RenderOptions{}, 2);
  std::vector<CameraPose> poses;
  std::vector<BoardView> views;
  for (int camera = 0; camera < 2; ++camera) {
    const cv::Mat gray = gray_of(renderer.render(camera, target, truth_pose, 100));
    const BoardDetection detection = detect_board(gray, board);
    ASSERT_TRUE(detection.found) << "cam" << camera;
    const std::optional<BoardView> view = canonical_view(gray, detection.view(), board);
    ASSERT_TRUE(view) << "cam" << camera;
    const CameraPose pose = solve_camera_pose(rig.cameras[camera], *view, board, placement);
    test::expect_pose_near_truth(pose, rig.cameras[camera], camera);
    poses.push_back(pose);
    views.push_back(*view);
  }
  const BoardAgreement agreement =
      test::agreement_of_solved(rig.cameras, poses, views, board, placement);
  // The side camera decodes only some of the squashed markers: the cameras share a few corners.
  EXPECT_GE(agreement.corners, 4);
  EXPECT_LT(agreement.mean_error_m, 0.003);
  EXPECT_TRUE(judge_extrinsics(poses, agreement).good);
}

}  // namespace
}  // namespace handgrid::calibration
