// Blur and contrast come from the detection's edge profile; repeats are found by corner distance,
// which needs no calibration yet (a pose comparison would).
#include "algorithms/calibration/view_selection.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace handgrid::calibration {

const char* view_rejection_text(ViewRejection rejection) {
  switch (rejection) {
    case ViewRejection::none:
      return "accepted";
    case ViewRejection::no_board:
      return "no complete board found";
    case ViewRejection::blurred:
      return "blurred (hold the board still, check the focus)";
    case ViewRejection::low_contrast:
      return "too little contrast (light the board evenly, avoid glare)";
    case ViewRejection::duplicate:
      return "repeats an earlier view (move or tilt the board)";
    case ViewRejection::too_few_corners:
      return "too little of the board in view (bring more of it into the image)";
    case ViewRejection::collinear_corners:
      return "the corners seen lie on one line (bring more rows of the board into view)";
  }
  return "unknown";
}

double mean_corner_distance_px(const std::vector<cv::Point2f>& a,
                               const std::vector<cv::Point2f>& b) {
  if (a.size() != b.size() || a.empty()) {
    throw std::invalid_argument("mean_corner_distance_px: detections of different boards");
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += cv::norm(a[i] - b[i]);
  return sum / static_cast<double>(a.size());
}

namespace {

// Mean distance over the corners both views name, or infinity when they share under half of the
// candidate's corners (then it shows a different part of the board).
double shared_corner_distance_px(const BoardView& accepted, const BoardView& candidate) {
  std::map<int, cv::Point2f> seen;
  for (std::size_t i = 0; i < accepted.corners.size(); ++i) {
    seen[accepted.id_of(i)] = accepted.corners[i];
  }
  double sum = 0.0;
  std::size_t shared = 0;
  for (std::size_t i = 0; i < candidate.corners.size(); ++i) {
    const auto found = seen.find(candidate.id_of(i));
    if (found == seen.end()) continue;
    sum += cv::norm(found->second - candidate.corners[i]);
    ++shared;
  }
  if (shared == 0 || 2 * shared < candidate.corners.size()) {
    return std::numeric_limits<double>::infinity();
  }
  return sum / static_cast<double>(shared);
}

}  // namespace

double view_distance_px(const BoardView& a, const BoardView& b) {
  if (!a.ids.empty() || !b.ids.empty()) return shared_corner_distance_px(a, b);
  if (a.corners.size() != b.corners.size() || a.corners.empty()) {
    return std::numeric_limits<double>::infinity();
  }
  // The same chessboard may be reported from its other end; either order is the same view.
  const std::vector<cv::Point2f> reversed(b.corners.rbegin(), b.corners.rend());
  return std::min(mean_corner_distance_px(a.corners, b.corners),
                  mean_corner_distance_px(a.corners, reversed));
}

ViewRejection judge_view(const BoardDetection& candidate, const std::vector<BoardView>& accepted,
                         const cv::Size& image_size, const ViewSelectionLimits& limits,
                         int* duplicate_of) {
  if (!candidate.found) return ViewRejection::no_board;
  const bool partial = !candidate.ids.empty();
  if (partial && static_cast<int>(candidate.corners.size()) < limits.min_partial_corners) {
    return ViewRejection::too_few_corners;
  }
  if (candidate.collinear) return ViewRejection::collinear_corners;
  if (candidate.contrast_grey < limits.min_contrast_grey) return ViewRejection::low_contrast;
  if (candidate.edge_width_px > limits.max_edge_width_px) return ViewRejection::blurred;
  const double diagonal_px = std::hypot(image_size.width, image_size.height);
  const double duplicate_px = limits.duplicate_fraction_of_diagonal * diagonal_px;
  const BoardView view = candidate.view();
  for (std::size_t i = 0; i < accepted.size(); ++i) {
    if (view_distance_px(accepted[i], view) < duplicate_px) {
      if (duplicate_of != nullptr) *duplicate_of = static_cast<int>(i);
      return ViewRejection::duplicate;
    }
  }
  return ViewRejection::none;
}

}  // namespace handgrid::calibration
