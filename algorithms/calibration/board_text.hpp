// A board as the integrator names it on the command line or the console: "9x6" inner corners of
// a chessboard, or "charuco:10x7" squares of a ChArUco board, with its measured sizes.
#pragma once

#include "algorithms/calibration/board.hpp"

#include <string>
#include <string_view>

namespace handgrid::calibration {

struct BoardText {
  std::string board = "9x6";
  double square_mm = 25.0;
  double marker_mm = 0.0;  // ChArUco only; 0 when not given
  std::string dictionary = "DICT_5X5_100";
};

// The board, or an empty `error` naming the bad value and the fix. A chessboard needs inner-corner
// counts that differ (its rotation would be ambiguous); a ChArUco board a marker smaller than its
// squares and a dictionary with a marker for every white square.
BoardSpec board_from_text(const BoardText& text, std::string& error);

}  // namespace handgrid::calibration
