// Q16 skin fractions: the fraction by a 2^40-scaled reciprocal of 255 * area is rounded to the
// nearest Q16 unit (the reciprocal's own rounding moves it by far less than one unit), the
// product of two Q16 values is rounded back to Q16, so each factor is off by at most 2^-17.
#include "algorithms/tracker/occupancy_likelihood_q16.hpp"

#include "algorithms/tracker/occupancy_likelihood.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

namespace handgrid::tracker {

OccupancyLikelihoodQ16::OccupancyLikelihoodQ16(int min_cameras_seeing)
    : min_cameras_seeing_(min_cameras_seeing) {
  if (min_cameras_seeing < 1) throw std::invalid_argument("min_cameras_seeing must be >= 1");
}

void OccupancyLikelihoodQ16::build_reciprocals(const ScreenRectangles& rectangles) {
  reciprocals_.assign(static_cast<std::size_t>(rectangles.camera_count()) *
                          static_cast<std::size_t>(rectangles.cell_count()),
                      0);
  for (int c = 0; c < rectangles.camera_count(); ++c) {
    for (int cell = 0; cell < rectangles.cell_count(); ++cell) {
      const ScreenRectangle& r = rectangles.at(c, cell);
      if (!r.visible()) continue;
      const std::uint64_t denominator = 255u * static_cast<std::uint64_t>(r.area_px);
      reciprocals_[static_cast<std::size_t>(c) * rectangles.cell_count() + cell] =
          ((std::uint64_t{1} << 40) + denominator / 2) / denominator;
    }
  }
  reciprocals_of_ = &rectangles;
}

void OccupancyLikelihoodQ16::compute(const ScreenRectangles& rectangles,
                                     const std::vector<cv::Mat>& masks,
                                     std::vector<LikelihoodQ16>& likelihood_q16) {
  const int cameras = rectangles.camera_count();
  compute_mask_integrals(rectangles, masks, integrals_);
  if (reciprocals_of_ != &rectangles) build_reciprocals(rectangles);
  const int needed = std::min(min_cameras_seeing_, present_camera_count(masks));
  likelihood_q16.resize(static_cast<std::size_t>(rectangles.cell_count()));
  for (int cell = 0; cell < rectangles.cell_count(); ++cell) {
    std::uint64_t product = kOneQ16;
    int seeing = 0;
    for (int c = 0; c < cameras; ++c) {
      if (masks[static_cast<std::size_t>(c)].empty()) continue;
      const ScreenRectangle& r = rectangles.at(c, cell);
      if (!r.visible()) continue;
      ++seeing;
      const cv::Mat& integral = integrals_[c];
      const std::int32_t sum_255 =
          integral.at<std::int32_t>(r.y1, r.x1) - integral.at<std::int32_t>(r.y0, r.x1) -
          integral.at<std::int32_t>(r.y1, r.x0) + integral.at<std::int32_t>(r.y0, r.x0);
      const std::uint64_t reciprocal =
          reciprocals_[static_cast<std::size_t>(c) * rectangles.cell_count() + cell];
      const std::uint64_t fraction_q16 = std::min<std::uint64_t>(
          kOneQ16, (static_cast<std::uint64_t>(sum_255) * reciprocal + (1u << 23)) >> 24);
      product = (product * fraction_q16 + (kOneQ16 / 2)) >> 16;
    }
    likelihood_q16[cell] = seeing >= needed && seeing > 0 ? static_cast<LikelihoodQ16>(product) : 0;
  }
}

}  // namespace handgrid::tracker
