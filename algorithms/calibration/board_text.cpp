// The one reader of board names, shared by the command line and the serial console so that the
// two accept the same boards and explain a mistake the same way.
#include "algorithms/calibration/board_text.hpp"

#include "algorithms/calibration/charuco_detection.hpp"

#include <opencv2/aruco/dictionary.hpp>

#include <optional>
#include <sstream>

namespace handgrid::calibration {

BoardSpec board_from_text(const BoardText& text, std::string& error) {
  error.clear();
  BoardSpec board;
  const bool charuco = text.board.rfind("charuco:", 0) == 0;
  int cols = 0, rows = 0;
  char x = 0;
  std::istringstream in(charuco ? text.board.substr(8) : text.board);
  const bool parsed =
      static_cast<bool>(in >> cols >> x >> rows) && (x == 'x' || x == 'X') && in.eof();
  if (text.square_mm < 2.0 || text.square_mm > 500.0) {
    error = "square size " + std::to_string(text.square_mm) +
            " mm: expected 2 to 500 mm, the measured side of one printed square";
    return board;
  }
  board.square_m = text.square_mm / 1000.0;
  if (!charuco) {
    if (!parsed || cols < 3 || rows < 3 || cols == rows) {
      error = "board " + text.board +
              ": expected the inner-corner count as COLSxROWS, e.g. 9x6 for a board of 10x7 "
              "squares (at least 3 each way, and different so its rotation is known), or "
              "charuco:COLSxROWS squares";
      return board;
    }
    board.inner_cols = cols;
    board.inner_rows = rows;
    return board;
  }
  if (!parsed || cols < 3 || rows < 3) {
    error = "board " + text.board +
            ": expected charuco:COLSxROWS with the count of squares, e.g. charuco:10x7 (at "
            "least 3 each way)";
    return board;
  }
  board.kind = BoardKind::charuco;
  board.inner_cols = cols - 1;
  board.inner_rows = rows - 1;
  if (text.marker_mm <= 0.0) {
    error = "board " + text.board +
            " needs the marker size, the printed side of one ArUco "
            "marker, measured";
    return board;
  }
  if (text.marker_mm >= text.square_mm) {
    error = "marker size " + std::to_string(text.marker_mm) +
            " mm is not smaller than the square: measure a marker's black border, not its square";
    return board;
  }
  board.marker_m = text.marker_mm / 1000.0;
  const std::optional<int> dictionary = charuco_dictionary_from_name(text.dictionary);
  if (!dictionary) {
    error = "dictionary " + text.dictionary + ": not an ArUco dictionary; one of " +
            charuco_dictionary_names();
    return board;
  }
  board.dictionary = *dictionary;
  const int markers = (cols * rows) / 2;
  if (cv::aruco::getPredefinedDictionary(board.dictionary)->bytesList.rows < markers) {
    error = "dictionary " + text.dictionary + " has fewer markers than the " +
            std::to_string(markers) + " of a " + text.board +
            " board: give the dictionary the board was generated with";
  }
  return board;
}

}  // namespace handgrid::calibration
