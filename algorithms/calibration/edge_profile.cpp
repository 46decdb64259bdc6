// The edge between two neighbouring inner corners separates a black from a white square, so a
// profile across its midpoint rises from the black to the white level once.
#include "algorithms/calibration/edge_profile.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace handgrid::calibration {

namespace {

double bilinear(const cv::Mat& gray, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= gray.cols || y0 + 1 >= gray.rows) return -1.0;
  const double fx = x - x0, fy = y - y0;
  const auto at = [&](int xx, int yy) {
    return static_cast<double>(gray.at<std::uint8_t>(yy, xx));
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
         fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

double median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// 10-90 % rise width and contrast of one profile across an edge; false when it does not rise
// once from one level to another.
bool rise_of(std::vector<double> profile, double step_px, double& width_px, double& contrast) {
  if (profile.front() > profile.back()) std::reverse(profile.begin(), profile.end());
  const std::size_t flat = std::max<std::size_t>(2, profile.size() / 8);
  double low = 0.0, high = 0.0;
  for (std::size_t i = 0; i < flat; ++i) {
    low += profile[i];
    high += profile[profile.size() - 1 - i];
  }
  low /= static_cast<double>(flat);
  high /= static_cast<double>(flat);
  contrast = high - low;
  if (contrast < 10.0) return false;
  const auto crossing = [&](double level) {
    for (std::size_t i = 1; i < profile.size(); ++i) {
      if (profile[i] >= level) {
        const double span = profile[i] - profile[i - 1];
        const double t = span > 0.0 ? (level - profile[i - 1]) / span : 0.0;
        return (static_cast<double>(i) - 1.0 + t) * step_px;
      }
    }
    return static_cast<double>(profile.size()) * step_px;
  };
  width_px = crossing(low + 0.9 * contrast) - crossing(low + 0.1 * contrast);
  return width_px >= 0.0;
}

}  // namespace

EdgeSharpness measure_edge_sharpness(const cv::Mat& gray, const BoardView& view,
                                     const BoardSpec& board) {
  std::map<int, cv::Point2f> by_id;
  for (std::size_t i = 0; i < view.corners.size(); ++i) by_id[view.id_of(i)] = view.corners[i];
  const double clear_fraction = board.kind == BoardKind::charuco && board.square_m > 0.0
                                    ? 0.5 * (board.square_m - board.marker_m) / board.square_m
                                    : 0.5;
  constexpr double kStepPx = 0.25;
  std::vector<double> widths, contrasts;
  for (const auto& [id, a] : by_id) {
    const int col = id % board.inner_cols;
    for (const int neighbour : {col + 1 < board.inner_cols ? id + 1 : -1, id + board.inner_cols}) {
      const auto found = by_id.find(neighbour);
      if (neighbour < 0 || found == by_id.end()) continue;
      const cv::Point2f b = found->second;
      const double spacing_px = cv::norm(b - a);
      const double half_px = 0.8 * clear_fraction * spacing_px;
      if (half_px < 1.5) continue;
      const cv::Point2d mid = 0.5 * (cv::Point2d(a) + cv::Point2d(b));
      const cv::Point2d normal(-(b.y - a.y) / spacing_px, (b.x - a.x) / spacing_px);
      std::vector<double> profile;
      bool inside = true;
      for (double t = -half_px; t <= half_px && inside; t += kStepPx) {
        const double v = bilinear(gray, mid.x + t * normal.x, mid.y + t * normal.y);
        inside = v >= 0.0;
        profile.push_back(v);
      }
      double width_px = 0.0, contrast = 0.0;
      if (inside && rise_of(std::move(profile), kStepPx, width_px, contrast)) {
        widths.push_back(width_px);
        contrasts.push_back(contrast);
      }
    }
  }
  EdgeSharpness sharpness;
  sharpness.edges = static_cast<int>(widths.size());
  if (!widths.empty()) {
    sharpness.edge_width_px = median(widths);
    sharpness.contrast_grey = median(contrasts);
  }
  return sharpness;
}

}  // namespace handgrid::calibration
