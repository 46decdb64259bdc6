// Blur and contrast come from the detection's edge profile; repeats are found by corner distance,
// which needs no calibration yet (a pose comparison would).
#include "algorithms/calibration/view_selection.hpp"

#include <cmath>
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

ViewRejection judge_view(const BoardDetection& candidate,
                         const std::vector<std::vector<cv::Point2f>>& accepted_corners,
                         const cv::Size& image_size, const ViewSelectionLimits& limits,
                         int* duplicate_of) {
  if (!candidate.found) return ViewRejection::no_board;
  if (candidate.contrast_grey < limits.min_contrast_grey) return ViewRejection::low_contrast;
  if (candidate.edge_width_px > limits.max_edge_width_px) return ViewRejection::blurred;
  const double diagonal_px = std::hypot(image_size.width, image_size.height);
  const double duplicate_px = limits.duplicate_fraction_of_diagonal * diagonal_px;
  for (std::size_t i = 0; i < accepted_corners.size(); ++i) {
    if (accepted_corners[i].size() != candidate.corners.size()) continue;
    // The same board may be reported from its other end; either order counts as the same view.
    std::vector<cv::Point2f> reversed(candidate.corners.rbegin(), candidate.corners.rend());
    const double distance_px =
        std::min(mean_corner_distance_px(accepted_corners[i], candidate.corners),
                 mean_corner_distance_px(accepted_corners[i], reversed));
    if (distance_px < duplicate_px) {
      if (duplicate_of != nullptr) *duplicate_of = static_cast<int>(i);
      return ViewRejection::duplicate;
    }
  }
  return ViewRejection::none;
}

}  // namespace handgrid::calibration
