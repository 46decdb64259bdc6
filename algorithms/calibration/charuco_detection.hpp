// ChArUco boards: OpenCV's board object for a BoardSpec, marker dictionaries by name, and the
// detection of the board's corners, which need not all be in view.
#pragma once

#include "algorithms/calibration/board.hpp"
#include "algorithms/calibration/corner_detection.hpp"

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace handgrid::calibration {

// "DICT_5X5_100" or "5x5_100" (any case) to cv::aruco::PREDEFINED_DICTIONARY_NAME.
std::optional<int> charuco_dictionary_from_name(std::string_view name);
std::string charuco_dictionary_name(int dictionary);
// The names charuco_dictionary_from_name() accepts, comma-separated, for error messages.
std::string charuco_dictionary_names();

// The board as OpenCV's aruco module describes it: (inner_cols + 1) x (inner_rows + 1) squares.
cv::Ptr<cv::aruco::CharucoBoard> opencv_charuco_board(const BoardSpec& board);

// OpenCV numbers the corners from the top left of the print with y down the print, a frame
// whose z points into the printed face; board_points_m() starts at the bottom left with y up.
int charuco_canonical_id(const BoardSpec& board, int opencv_corner_id);
// A point of OpenCV's board frame (a marker corner) in board_points_m()'s frame.
cv::Point3d charuco_point_in_board_frame(const BoardSpec& board, const cv::Point3f& opencv_m);

// Markers by cv::aruco::detectMarkers, the corners between them by
// cv::aruco::interpolateCornersCharuco (sub-pixel refined), ids canonical. found is true from
// one corner on; judge_view() decides whether the view has enough of them.
BoardDetection detect_charuco_board(const cv::Mat& gray, const BoardSpec& board);

}  // namespace handgrid::calibration
