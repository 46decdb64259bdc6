// The classic detector refined by cv::cornerSubPix first: it is fast and, on OpenCV's sample
// photographs, the more accurate. Its refinement window follows the board's size in the image
// because a fixed 11x11 window straddles corners on a distant board. cv::findChessboardCornersSB
// (sub-pixel by itself) is the fallback for rotated, foreshortened boards the classic one misses,
// when there is time for it.
#include "algorithms/calibration/corner_detection.hpp"

#include "algorithms/calibration/charuco_detection.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <limits>

namespace handgrid::calibration {

namespace {

double min_corner_spacing_px(const std::vector<cv::Point2f>& corners, const BoardSpec& board) {
  double spacing = std::numeric_limits<double>::infinity();
  for (int r = 0; r < board.inner_rows; ++r) {
    for (int c = 0; c < board.inner_cols; ++c) {
      const cv::Point2f p = corners[static_cast<std::size_t>(r * board.inner_cols + c)];
      if (c + 1 < board.inner_cols) {
        spacing = std::min(
            spacing, cv::norm(corners[static_cast<std::size_t>(r * board.inner_cols + c + 1)] - p));
      }
      if (r + 1 < board.inner_rows) {
        spacing = std::min(
            spacing,
            cv::norm(corners[static_cast<std::size_t>((r + 1) * board.inner_cols + c)] - p));
      }
    }
  }
  return spacing;
}

}  // namespace

BoardDetection detect_board(const cv::Mat& gray, const BoardSpec& board, DetectionEffort effort) {
  if (board.kind == BoardKind::charuco) return detect_charuco_board(gray, board);
  BoardDetection detection;
  std::vector<cv::Point2f> corners;
  const int flags =
      cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK;
  // The classic detector's search takes 0.1-0.3 s on a full 640x480 scene with a board but a
  // tenth of that at half size; the corners are then refined at full size all the same.
  bool found = false;
  if (effort == DetectionEffort::live && gray.cols >= 640) {
    cv::Mat half;
    cv::resize(gray, half, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    found = cv::findChessboardCorners(half, board.pattern_size(), corners, flags);
    // Pixel centres: half-size pixel x covers full-size pixels 2x and 2x + 1.
    for (cv::Point2f& p : corners) p = p * 2.0f + cv::Point2f(0.5f, 0.5f);
  }
  // A distant board's squares are too small at half size.
  if (!found) found = cv::findChessboardCorners(gray, board.pattern_size(), corners, flags);
  if (found) {
    const double spacing_px = min_corner_spacing_px(corners, board);
    const int half_window = std::clamp(static_cast<int>(spacing_px * 0.5), 2, 11);
    cv::cornerSubPix(gray, corners, cv::Size(half_window, half_window), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 40, 0.001));
  } else if (effort == DetectionEffort::live ||
             !cv::findChessboardCornersSB(gray, board.pattern_size(), corners,
                                          cv::CALIB_CB_NORMALIZE_IMAGE)) {
    return detection;
  }
  detection.found = true;
  detection.corners = std::move(corners);
  const cv::Scalar sharpness =
      cv::estimateChessboardSharpness(gray, board.pattern_size(), detection.corners);
  detection.edge_width_px = sharpness[0];
  detection.contrast_grey = sharpness[2] - sharpness[1];
  return detection;
}

}  // namespace handgrid::calibration
