// Chessboard corners in one image, refined to sub-pixel accuracy, with how sharp their edges are.
#pragma once

#include "algorithms/calibration/board.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace handgrid::calibration {

struct BoardDetection {
  bool found = false;
  std::vector<cv::Point2f> corners;  // pixels, in cv::findChessboardCorners order
  // Mean 10-90 % rise width of the board's black-white edges, pixels (cv::
  // estimateChessboardSharpness): about 1-2 px in focus, growing with defocus and motion blur.
  double edge_width_px = 0.0;
  double contrast_grey = 0.0;  // white minus black level on the board's edges
};

// gray: CV_8UC1. The classic detector refined by cv::cornerSubPix with a window half the corner
// spacing wide on each side, else the sector-based detector (sub-pixel by itself).
BoardDetection detect_board(const cv::Mat& gray, const BoardSpec& board);

}  // namespace handgrid::calibration
