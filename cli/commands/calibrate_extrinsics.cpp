// handgrid calibrate extrinsics: both cameras' poses in the desk frame from one view each of the
// board lying at a measured place on the desk; writes calibration.yaml.
#include "algorithms/calibration/corner_detection.hpp"
#include "algorithms/calibration/extrinsics.hpp"
#include "base/command_line.hpp"
#include "cli/commands/calibrate_inputs.hpp"
#include "cli/subcommand.hpp"

#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <iostream>

namespace handgrid::cli {

int run_calibrate_extrinsics(const Arguments& args) {
  CommandLine cli(
      "handgrid calibrate extrinsics",
      "Finds where both cameras are in the desk frame (formats.md: origin at the desk's left\n"
      "front corner, x to the worker's right, y away from the worker, z up). Lay the board\n"
      "flat, printed face up, its long side along x and its black corner squares on the\n"
      "worker's left; measure its first inner corner (the one next to the black corner square\n"
      "nearest the worker) and give it as --origin-m. Each camera must see the whole board.\n"
      "A ChArUco board (--board charuco:COLSxROWS) lies with its print upright as seen from\n"
      "the worker; its first corner is the print's bottom left inner corner, and a camera may\n"
      "see only part of it.\n"
      "Prints each camera's position, the reprojection error and the two cameras' agreement on\n"
      "the corners, and writes calibration.yaml. Exits 3 when the result is not good.");
  cli.option("intrinsics0", "FILE", "cam0's intrinsics (from calibrate intrinsics)", std::nullopt,
             true)
      .option("intrinsics1", "FILE", "cam1's intrinsics", std::nullopt, true)
      .option("image0", "IMAGE", "cam0's view of the board on the desk")
      .option("image1", "IMAGE", "cam1's view, taken without moving the board")
      .option("recording", "DIR", "take both views from a recording instead")
      .option("frame", "N", "frame of the recording", "0")
      .option("device0", "PATH", "take cam0's view live from this V4L2 camera instead")
      .option("device1", "PATH", "and cam1's from this one")
      .option("mode", "MODE", "capture mode of the live cameras", "yuyv 640x480@30")
      .option("origin-m", "X,Y,Z", "the board's first corner in the desk frame, metres",
              std::nullopt, true)
      .option("yaw-deg", "DEG", "the board's x axis turned from the desk's x axis about z", "0")
      .option("out", "FILE", "calibration to write", "calibration.yaml");
  add_board_options(cli, "40");
  if (!cli.parse(args)) return 0;

  const calibration::BoardSpec board = board_from(cli);
  if (!board.has_distinct_ends()) {
    throw UsageError("--board " + cli.get("board") +
                     ": the two ends of this board look alike, so its first corner is ambiguous; "
                     "use a board whose inner-corner counts add up to an odd number, e.g. 9x6");
  }
  const calibration::DeskBoardPlacement placement = placement_from(cli);
  std::vector<std::string> names;
  const std::vector<cv::Mat> images = frame_pair_from(cli, &names);
  const std::vector<CameraIntrinsics> intrinsics = {read_intrinsics(cli.get("intrinsics0")),
                                                    read_intrinsics(cli.get("intrinsics1"))};

  RigCalibration rig;
  rig.image_width = images[0].cols;
  rig.image_height = images[0].rows;
  std::vector<calibration::CameraPose> poses;
  std::vector<calibration::BoardView> views;
  for (std::size_t camera = 0; camera < 2; ++camera) {
    if (images[camera].size() != intrinsics[camera].image_size) {
      throw std::runtime_error(names[camera] + " is " + std::to_string(images[camera].cols) + "x" +
                               std::to_string(images[camera].rows) +
                               " but its intrinsics were fitted at " +
                               std::to_string(intrinsics[camera].image_size.width) + "x" +
                               std::to_string(intrinsics[camera].image_size.height) +
                               " (capture at the calibrated resolution)");
    }
    cv::Mat gray;
    cv::cvtColor(images[camera], gray, cv::COLOR_BGR2GRAY);
    const calibration::BoardDetection detection = calibration::detect_board(gray, board);
    // A ChArUco board may be partly hidden; its pose needs corners over more than one row.
    constexpr std::size_t kMinPartialCorners = 6;
    if (!detection.found || detection.collinear ||
        (!detection.ids.empty() && detection.corners.size() < kMinPartialCorners)) {
      throw std::runtime_error(
          names[camera] + ": " +
          (board.kind == calibration::BoardKind::charuco
               ? "too little of the " + cli.get("board") +
                     " board is visible (at least 6 corners over two rows; check --dictionary "
                     "and move the board or the camera)"
               : "the whole " + cli.get("board") +
                     " board is not visible (move it so this camera sees all of it, light it "
                     "evenly, or use a board with larger squares)"));
    }
    const auto ordered = calibration::canonical_view(gray, detection.view(), board);
    if (!ordered) {
      throw std::runtime_error(names[camera] +
                               ": cannot tell the board's black corner squares from its white "
                               "ones (avoid glare on the board, light it evenly)");
    }
    poses.push_back(
        calibration::solve_camera_pose(intrinsics[camera].calibration, *ordered, board, placement));
    views.push_back(*ordered);
    if (!ordered->ids.empty()) {
      std::cout << "cam" << camera << " sees " << ordered->corners.size() << " of the board's "
                << board.corner_count() << " corners\n";
    }
    CameraCalibration calibrated = intrinsics[camera].calibration;
    calibrated.R = poses.back().R;
    calibrated.t = poses.back().t;
    rig.cameras.push_back(calibrated);
  }
  const calibration::BoardAgreement agreement = calibration::board_agreement(
      rig.cameras, views, calibration::board_corners_world_m(board, placement));
  const calibration::ExtrinsicVerdict verdict = calibration::judge_extrinsics(poses, agreement);

  char line[200];
  for (std::size_t camera = 0; camera < 2; ++camera) {
    const cv::Vec3d& c = poses[camera].centre_m;
    std::snprintf(line, sizeof line,
                  "cam%zu at x %.3f y %.3f z %.3f m, board reprojected with %.3f px error\n",
                  camera, c[0], c[1], c[2], poses[camera].rms_px);
    std::cout << line;
  }
  std::snprintf(line, sizeof line,
                "the cameras agree on the board's %d corners within %.1f mm on average, %.1f mm "
                "at worst\n",
                agreement.corners, agreement.mean_error_m * 1000.0, agreement.max_error_m * 1000.0);
  std::cout << line;
  std::cout << "verdict: " << (verdict.good ? "good" : "redo") << "\n";
  for (const std::string& reason : verdict.reasons) std::cout << "  " << reason << "\n";
  write_calibration_atomically(cli.get("out"), rig);
  std::cout << "wrote " << cli.get("out") << "\n";
  return verdict.good ? 0 : 3;
}

}  // namespace handgrid::cli
