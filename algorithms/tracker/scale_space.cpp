// Scale-space levels by area averaging (cv::resize INTER_AREA).
#include "algorithms/tracker/scale_space.hpp"

#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace handgrid::tracker {

cv::Size scaled_size(cv::Size full_size_px, int level) {
  if (level < 0) throw std::invalid_argument("scale-space level must be >= 0");
  const int round_up = (1 << level) - 1;
  return {(full_size_px.width + round_up) >> level, (full_size_px.height + round_up) >> level};
}

cv::Point2d to_scaled_pixel(const cv::Point2d& full_px, cv::Size full_size_px, int level) {
  const cv::Size scaled = scaled_size(full_size_px, level);
  const double sx = static_cast<double>(scaled.width) / full_size_px.width;
  const double sy = static_cast<double>(scaled.height) / full_size_px.height;
  // Scale pixel edges, not pixel centres: edge coordinate = centre coordinate + 0.5.
  return {(full_px.x + 0.5) * sx - 0.5, (full_px.y + 0.5) * sy - 0.5};
}

void downsample(const cv::Mat& image, int level, cv::Mat& scaled) {
  if (level == 0) {
    image.copyTo(scaled);
    return;
  }
  cv::resize(image, scaled, scaled_size(image.size(), level), 0.0, 0.0, cv::INTER_AREA);
}

}  // namespace handgrid::tracker
