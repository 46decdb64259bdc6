// Board geometry and the colour test that fixes which end of the board a detection starts at.
#include "algorithms/calibration/board.hpp"

#include <array>
#include <cmath>

namespace handgrid::calibration {

std::vector<cv::Point3f> board_points_m(const BoardSpec& board) {
  std::vector<cv::Point3f> points;
  points.reserve(static_cast<std::size_t>(board.corner_count()));
  for (int r = 0; r < board.inner_rows; ++r) {
    for (int c = 0; c < board.inner_cols; ++c) {
      points.emplace_back(static_cast<float>(c * board.square_m),
                          static_cast<float>(r * board.square_m), 0.0f);
    }
  }
  return points;
}

std::vector<cv::Point3f> view_points_m(const BoardSpec& board, const BoardView& view) {
  const std::vector<cv::Point3f> all = board_points_m(board);
  std::vector<cv::Point3f> points;
  points.reserve(view.corners.size());
  for (std::size_t i = 0; i < view.corners.size(); ++i) {
    points.push_back(all.at(static_cast<std::size_t>(view.id_of(i))));
  }
  return points;
}

namespace {

// A labelling of the detected grid: corner (c, r) of the canonical order is detection index
// at(c, r).
struct GridLabelling {
  bool flip_cols = false;
  bool flip_rows = false;
  int cols = 0;
  int rows = 0;
  int at(int c, int r) const {
    return (flip_rows ? rows - 1 - r : r) * cols + (flip_cols ? cols - 1 - c : c);
  }
};

// Mean grey level in a small disc-sized window around the centre of the board square whose
// far corner is inner corner (c, r), c and r >= 1 (squares between inner corners only).
double square_grey(const cv::Mat& gray, const std::vector<cv::Point2f>& corners,
                   const GridLabelling& grid, int c, int r, double radius_px) {
  const cv::Point2f centre = (corners[grid.at(c - 1, r - 1)] + corners[grid.at(c, r - 1)] +
                              corners[grid.at(c - 1, r)] + corners[grid.at(c, r)]) *
                             0.25f;
  const int half = std::max(1, static_cast<int>(radius_px));
  const cv::Rect window(static_cast<int>(std::lround(centre.x)) - half,
                        static_cast<int>(std::lround(centre.y)) - half, 2 * half + 1, 2 * half + 1);
  const cv::Rect clipped = window & cv::Rect(0, 0, gray.cols, gray.rows);
  if (clipped.area() == 0) return -1.0;
  return cv::mean(gray(clipped))[0];
}

double cross_2d(const cv::Point2f& a, const cv::Point2f& b) { return a.x * b.y - a.y * b.x; }

}  // namespace

std::optional<std::vector<cv::Point2f>> canonical_corner_order(
    const cv::Mat& gray, const std::vector<cv::Point2f>& corners, const BoardSpec& board) {
  if (!board.has_distinct_ends() || board.inner_cols < 3 || board.inner_rows < 3 ||
      static_cast<int>(corners.size()) != board.corner_count() || gray.type() != CV_8UC1) {
    return std::nullopt;
  }
  constexpr double kMinContrastGrey = 12.0;
  for (const auto& [flip_cols, flip_rows] : std::array<std::pair<bool, bool>, 4>{
           {{false, false}, {true, true}, {true, false}, {false, true}}}) {
    const GridLabelling grid{flip_cols, flip_rows, board.inner_cols, board.inner_rows};
    const cv::Point2f origin = corners[grid.at(0, 0)];
    const cv::Point2f along_x = corners[grid.at(1, 0)] - origin;
    const cv::Point2f along_y = corners[grid.at(0, 1)] - origin;
    // Seen from the printed face with image y down, a right-handed board frame turns x to y
    // counter-clockwise on screen.
    if (cross_2d(along_x, along_y) >= 0.0) continue;
    const double radius_px = 0.2 * std::min(cv::norm(along_x), cv::norm(along_y));
    // Square (1, 1) has the colour of the outer corner square (0, 0); (2, 1) and (1, 2) the other.
    const double same = square_grey(gray, corners, grid, 1, 1, radius_px);
    const double other_a = square_grey(gray, corners, grid, 2, 1, radius_px);
    const double other_b = square_grey(gray, corners, grid, 1, 2, radius_px);
    if (same < 0.0 || other_a < 0.0 || other_b < 0.0) return std::nullopt;
    const double contrast = 0.5 * (other_a + other_b) - same;
    if (std::abs(contrast) < kMinContrastGrey) return std::nullopt;
    if (contrast < 0.0) continue;  // this end's corner square is white
    std::vector<cv::Point2f> ordered;
    ordered.reserve(corners.size());
    for (int r = 0; r < board.inner_rows; ++r) {
      for (int c = 0; c < board.inner_cols; ++c) ordered.push_back(corners[grid.at(c, r)]);
    }
    return ordered;
  }
  return std::nullopt;
}

std::optional<BoardView> canonical_view(const cv::Mat& gray, const BoardView& detected,
                                        const BoardSpec& board) {
  if (board.kind == BoardKind::charuco) {
    if (detected.corners.empty()) return std::nullopt;
    return detected;
  }
  std::optional<std::vector<cv::Point2f>> ordered =
      canonical_corner_order(gray, detected.corners, board);
  if (!ordered) return std::nullopt;
  return BoardView{std::move(*ordered), {}};
}

}  // namespace handgrid::calibration
