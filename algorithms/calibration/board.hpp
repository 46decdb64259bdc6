// The printed chessboard target: its inner-corner grid, corner positions on the board, and the
// canonical order of detected corners that makes "the board's first corner" a physical place.
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace handgrid::calibration {

struct BoardSpec {
  int inner_cols = 9;  // inner corners along a row (the board's x axis)
  int inner_rows = 6;  // inner corners along a column (the board's y axis)
  double square_m = 0.025;

  cv::Size pattern_size() const { return {inner_cols, inner_rows}; }
  int corner_count() const { return inner_cols * inner_rows; }
  // The two ends of the board print differently (a black and a white corner square) only when
  // the square counts along the two sides differ in parity, i.e. inner_cols + inner_rows is odd.
  bool has_distinct_ends() const { return (inner_cols + inner_rows) % 2 == 1; }
};

// Inner corners in the board frame, metres, row by row: corner (c, r) at (c*square, r*square, 0),
// the order cv::findChessboardCorners reports them in.
std::vector<cv::Point3f> board_points_m(const BoardSpec& board);

// cv::findChessboardCorners may start at either end of the board and run either way. The
// canonical order starts at the inner corner whose outer corner square is black and runs so that
// the board frame (x along a row, y down the columns) is right-handed with z out of the printed
// face, toward the camera. board_points_m() then names the same physical corner in every camera.
// Returns nullopt when the ends look alike (has_distinct_ends() is false) or the squares' colours
// cannot be told apart in this image.
std::optional<std::vector<cv::Point2f>> canonical_corner_order(
    const cv::Mat& gray, const std::vector<cv::Point2f>& corners, const BoardSpec& board);

}  // namespace handgrid::calibration
