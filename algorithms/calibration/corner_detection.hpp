// Board corners in one image, refined to sub-pixel accuracy, with how sharp their edges are.
#pragma once

#include "algorithms/calibration/board.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace handgrid::calibration {

struct BoardDetection {
  bool found = false;
  // Pixels. A chessboard: every corner, in cv::findChessboardCorners order. A ChArUco board: the
  // corners seen, which may be part of the board, named by ids.
  std::vector<cv::Point2f> corners;
  // Mean 10-90 % rise width of the board's black-white edges, pixels (cv::
  // estimateChessboardSharpness): about 1-2 px in focus, growing with defocus and motion blur.
  double edge_width_px = 0.0;
  double contrast_grey = 0.0;  // white minus black level on the board's edges
  std::vector<int> ids;        // BoardView::ids: empty for a chessboard
  // A ChArUco view whose corners lie on one line fixes no homography: it cannot be used.
  bool collinear = false;

  BoardView view() const { return BoardView{corners, ids}; }
};

// How hard to look. A live stream is searched at frame rate, where the sector-based chessboard
// detector (about half a second a frame) cannot keep up; a board held still is found by the
// classic one in the next frames anyway.
enum class DetectionEffort { thorough, live };

// gray: CV_8UC1. A chessboard: the classic detector refined by cv::cornerSubPix with a window
// half the corner spacing wide on each side, else (thorough only) the sector-based detector
// (sub-pixel by itself). A ChArUco board: detect_charuco_board().
BoardDetection detect_board(const cv::Mat& gray, const BoardSpec& board,
                            DetectionEffort effort = DetectionEffort::thorough);

}  // namespace handgrid::calibration
