// How sharp and how contrasted a detected board's black-white edges are, measured across the
// edge between neighbouring corners: what cv::estimateChessboardSharpness reports for a complete
// chessboard, for any board view (a ChArUco board, part of a board).
#pragma once

#include "algorithms/calibration/board.hpp"

#include <opencv2/core.hpp>

namespace handgrid::calibration {

struct EdgeSharpness {
  int edges = 0;               // edges measured
  double edge_width_px = 0.0;  // median 10-90 % rise width
  double contrast_grey = 0.0;  // median white minus black level
};

// gray: CV_8UC1; view ids canonical. Samples each edge only as far from it as the board stays
// one colour (a ChArUco marker's border starts (square - marker) / 2 from the edge).
EdgeSharpness measure_edge_sharpness(const cv::Mat& gray, const BoardView& view,
                                     const BoardSpec& board);

}  // namespace handgrid::calibration
