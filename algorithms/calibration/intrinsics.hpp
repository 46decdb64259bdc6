// cv::calibrateCamera on the accepted views: intrinsics, distortion, overall and per-view RMS.
#pragma once

#include "algorithms/calibration/board.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace handgrid::calibration {

struct IntrinsicFit {
  cv::Matx33d K = cv::Matx33d::eye();
  cv::Vec<double, 5> D{};  // k1 k2 p1 p2 k3
  double rms_px = 0.0;     // over every corner of every view
  std::vector<double> view_rms_px;
  // Board pose per view, board -> camera (Rodrigues vector, metres).
  std::vector<cv::Vec3d> board_rvec;
  std::vector<cv::Vec3d> board_tvec_m;
  // One standard deviation of fx, fy, cx, cy as the fit estimates it, pixels.
  cv::Vec4d intrinsic_std_px{};
};

struct IntrinsicFitOptions {
  // Webcam lenses up to about 90 degrees need no sixth-order term; fitting it on few views lets
  // it trade off against k1 and k2 and extrapolate badly in the corners.
  bool fit_k3 = false;
};

// views: corners per view, complete boards or named parts of one. Throws std::invalid_argument
// with fewer than three views (the fit is underdetermined).
IntrinsicFit fit_intrinsics(const std::vector<BoardView>& views, const BoardSpec& board,
                            const cv::Size& image_size, const IntrinsicFitOptions& options = {});

// Angle between the board's normal and the camera's optical axis, radians: 0 facing the camera.
double board_tilt_rad(const cv::Vec3d& board_rvec);

}  // namespace handgrid::calibration
