// The printed calibration target, a chessboard or a ChArUco board (a chessboard with ArUco
// markers in its white squares): its inner-corner grid, corner positions on the board, and the
// canonical order of detected corners that makes "the board's first corner" a physical place.
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace handgrid::calibration {

enum class BoardKind { chessboard, charuco };

struct BoardSpec {
  int inner_cols = 9;  // inner corners along a row (the board's x axis)
  int inner_rows = 6;  // inner corners along a column (the board's y axis)
  double square_m = 0.025;
  BoardKind kind = BoardKind::chessboard;
  // ChArUco only: the printed marker side and the marker dictionary
  // (cv::aruco::PREDEFINED_DICTIONARY_NAME, e.g. DICT_5X5_100).
  double marker_m = 0.0;
  int dictionary = 0;

  cv::Size pattern_size() const { return {inner_cols, inner_rows}; }
  int corner_count() const { return inner_cols * inner_rows; }
  // The two ends of the board print differently (a black and a white corner square) only when
  // the square counts along the two sides differ in parity, i.e. inner_cols + inner_rows is odd.
  // A ChArUco board's markers name every corner, so its ends never look alike.
  bool has_distinct_ends() const {
    return kind == BoardKind::charuco || (inner_cols + inner_rows) % 2 == 1;
  }
};

// One view's corners and which board corner each one is. ids index board_points_m(); an empty
// ids list stands for the complete board in board_points_m() order (a chessboard detection).
struct BoardView {
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;

  int id_of(std::size_t i) const { return ids.empty() ? static_cast<int>(i) : ids[i]; }
};

// board_points_m() of the view's corners, in the view's order.
std::vector<cv::Point3f> view_points_m(const BoardSpec& board, const BoardView& view);

// Inner corners in the board frame, metres, row by row: corner (c, r) at (c*square, r*square, 0),
// the order cv::findChessboardCorners reports them in. A ChArUco board's frame has its origin at
// the bottom left inner corner of the print (as cv::aruco::CharucoBoard::draw renders it), x to
// the right and y up the print, z out of the printed face.
std::vector<cv::Point3f> board_points_m(const BoardSpec& board);

// cv::findChessboardCorners may start at either end of the board and run either way. The
// canonical order starts at the inner corner whose outer corner square is black and runs so that
// the board frame (x along a row, y down the columns) is right-handed with z out of the printed
// face, toward the camera. board_points_m() then names the same physical corner in every camera.
// Returns nullopt when the ends look alike (has_distinct_ends() is false) or the squares' colours
// cannot be told apart in this image.
std::optional<std::vector<cv::Point2f>> canonical_corner_order(
    const cv::Mat& gray, const std::vector<cv::Point2f>& corners, const BoardSpec& board);

// The view in the canonical board frame: a chessboard's corners through canonical_corner_order(),
// a ChArUco view as detected (its ids are canonical already). nullopt as above.
std::optional<BoardView> canonical_view(const cv::Mat& gray, const BoardView& detected,
                                        const BoardSpec& board);

}  // namespace handgrid::calibration
