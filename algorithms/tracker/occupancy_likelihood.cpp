// Integral-image evaluation of the screen rectangles and the product over cameras.
#include "algorithms/tracker/occupancy_likelihood.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

namespace handgrid::tracker {

int skin_pixel_count(const cv::Mat& mask_integral, const ScreenRectangle& r) {
  const int sum = mask_integral.at<int>(r.y1, r.x1) - mask_integral.at<int>(r.y0, r.x1) -
                  mask_integral.at<int>(r.y1, r.x0) + mask_integral.at<int>(r.y0, r.x0);
  return sum / 255;
}

void compute_mask_integrals(const ScreenRectangles& rectangles, const std::vector<cv::Mat>& masks,
                            std::vector<cv::Mat>& integrals) {
  if (static_cast<int>(masks.size()) != rectangles.camera_count()) {
    throw std::invalid_argument("occupancy likelihood: need one mask per camera");
  }
  integrals.resize(masks.size());
  for (std::size_t c = 0; c < masks.size(); ++c) {
    // An absent camera's integral keeps its buffer for when the camera is back.
    if (masks[c].empty()) continue;
    if (masks[c].type() != CV_8UC1 || masks[c].size() != rectangles.image_size_px()) {
      throw std::invalid_argument(
          "occupancy likelihood: mask size or type does not match the "
          "screen rectangles' scale level");
    }
    cv::integral(masks[c], integrals[c], CV_32S);
  }
}

int present_camera_count(const std::vector<cv::Mat>& masks) {
  return static_cast<int>(
      std::count_if(masks.begin(), masks.end(), [](const cv::Mat& m) { return !m.empty(); }));
}

OccupancyLikelihood::OccupancyLikelihood(int min_cameras_seeing)
    : min_cameras_seeing_(min_cameras_seeing) {
  if (min_cameras_seeing < 1) throw std::invalid_argument("min_cameras_seeing must be >= 1");
}

void OccupancyLikelihood::compute(const ScreenRectangles& rectangles,
                                  const std::vector<cv::Mat>& masks,
                                  std::vector<float>& likelihood) {
  const int cameras = rectangles.camera_count();
  compute_mask_integrals(rectangles, masks, integrals_);
  const int needed = std::min(min_cameras_seeing_, present_camera_count(masks));
  likelihood.resize(static_cast<std::size_t>(rectangles.cell_count()));
  for (int cell = 0; cell < rectangles.cell_count(); ++cell) {
    float product = 1.f;
    int seeing = 0;
    for (int c = 0; c < cameras; ++c) {
      if (masks[static_cast<std::size_t>(c)].empty()) continue;
      const ScreenRectangle& r = rectangles.at(c, cell);
      if (!r.visible()) continue;
      ++seeing;
      product *= static_cast<float>(skin_pixel_count(integrals_[c], r)) / r.area_px;
    }
    likelihood[cell] = seeing >= needed && seeing > 0 ? product : 0.f;
  }
}

}  // namespace handgrid::tracker
