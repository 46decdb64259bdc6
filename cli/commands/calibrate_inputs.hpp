// What the calibrate subcommands read: board specifications, image folders, single-camera
// intrinsics files, frame pairs from images or a recording. Errors name the file and the fix.
#pragma once

#include "algorithms/calibration/board.hpp"
#include "algorithms/calibration/extrinsics.hpp"
#include "algorithms/geometry/camera_model.hpp"
#include "base/command_line.hpp"

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace handgrid::cli {

// --board "9x6" (inner corners) plus --square-mm, or "charuco:10x7" (squares) plus --square-mm,
// --marker-mm and --dictionary; throws UsageError naming the option.
calibration::BoardSpec board_from(const CommandLine& cli);
// Declares the options board_from() reads.
void add_board_options(CommandLine& cli, const char* default_square_mm);
// --origin-m X,Y,Z and --yaw-deg.
calibration::DeskBoardPlacement placement_from(const CommandLine& cli);

// Images (.png, .jpg, .jpeg, .bmp) in a folder, sorted by name; throws when there are none.
std::vector<std::filesystem::path> image_files(const std::filesystem::path& dir);
// 8-bit BGR; throws naming the file when it cannot be read.
cv::Mat read_image_file(const std::filesystem::path& file);

// One camera's intrinsics as `handgrid calibrate intrinsics` writes them (OpenCV YAML: camera,
// image_width, image_height, K, D, rms_px).
struct CameraIntrinsics {
  std::string camera;
  cv::Size image_size;
  CameraCalibration calibration;  // R, t identity and zero
  double rms_px = 0.0;
};
void write_intrinsics(const std::filesystem::path& file, const CameraIntrinsics& intrinsics);
CameraIntrinsics read_intrinsics(const std::filesystem::path& file);

// One BGR frame of a live V4L2 camera, taken after a second of streaming (exposure settled).
cv::Mat grab_live_frame(const std::string& device, const std::string& mode);

// Both cameras' images of one instant: --image0/--image1, --recording DIR with --frame N, or
// --device0/--device1 (live, with --mode).
std::vector<cv::Mat> frame_pair_from(const CommandLine& cli, std::vector<std::string>* names);

// Writes beside the target and renames over it, so a failed run never leaves half a file.
void write_calibration_atomically(const std::filesystem::path& file, const RigCalibration& rig);

}  // namespace handgrid::cli
