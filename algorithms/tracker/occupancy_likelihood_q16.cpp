// Q16 skin fractions: the fraction by a 2^40-scaled reciprocal of 255 * area is rounded to the
// nearest Q16 unit (the reciprocal's own rounding moves it by far less than one unit), the
// product of two Q16 values is rounded back to Q16, so each factor is off by at most 2^-17.
// The integral images and the fractions are the integer kernels' (NEON on AArch64); the product
// over cameras stays scalar, as it is one multiply per camera and cell.
#include "algorithms/tracker/occupancy_likelihood_q16.hpp"

#include "algorithms/tracker/occupancy_likelihood.hpp"

#include <algorithm>
#include <stdexcept>

namespace handgrid::tracker {

OccupancyLikelihoodQ16::OccupancyLikelihoodQ16(int min_cameras_seeing)
    : min_cameras_seeing_(min_cameras_seeing) {
  if (min_cameras_seeing < 1) throw std::invalid_argument("min_cameras_seeing must be >= 1");
}

void OccupancyLikelihoodQ16::build_cell_tables(const ScreenRectangles& rectangles) {
  const std::size_t size = static_cast<std::size_t>(rectangles.camera_count()) *
                           static_cast<std::size_t>(rectangles.cell_count());
  corners_.assign(size, RectangleCorners{});
  reciprocals_.assign(size, 0);
  fractions_q16_.assign(size, 0);
  const int integral_cols = rectangles.image_size_px().width + 1;
  for (int c = 0; c < rectangles.camera_count(); ++c) {
    for (int cell = 0; cell < rectangles.cell_count(); ++cell) {
      const ScreenRectangle& r = rectangles.at(c, cell);
      if (!r.visible()) continue;
      const std::size_t i = static_cast<std::size_t>(c) * rectangles.cell_count() + cell;
      corners_[i] = rectangle_corners(r.x0, r.y0, r.x1, r.y1, integral_cols);
      const std::uint64_t denominator = 255u * static_cast<std::uint64_t>(r.area_px);
      reciprocals_[i] = ((std::uint64_t{1} << 40) + denominator / 2) / denominator;
    }
  }
  tables_of_ = &rectangles;
}

void OccupancyLikelihoodQ16::compute(const ScreenRectangles& rectangles,
                                     const std::vector<cv::Mat>& masks,
                                     std::vector<LikelihoodQ16>& likelihood_q16) {
  const int cameras = rectangles.camera_count();
  if (static_cast<int>(masks.size()) != cameras) {
    throw std::invalid_argument("occupancy likelihood: need one mask per camera");
  }
  if (tables_of_ != &rectangles) build_cell_tables(rectangles);
  const int cells = rectangles.cell_count();
  integrals_.resize(masks.size());
  for (int c = 0; c < cameras; ++c) {
    // An absent camera's integral keeps its buffer for when the camera is back.
    if (masks[c].empty()) continue;
    if (masks[c].type() != CV_8UC1 || masks[c].size() != rectangles.image_size_px()) {
      throw std::invalid_argument(
          "occupancy likelihood: mask size or type does not match the "
          "screen rectangles' scale level");
    }
    integral_u8(masks[c], integrals_[c]);
    const std::size_t first = static_cast<std::size_t>(c) * cells;
    skin_fractions_q16(integrals_[c].ptr<std::int32_t>(), corners_.data() + first,
                       reciprocals_.data() + first, cells, fractions_q16_.data() + first);
  }
  const int needed = std::min(min_cameras_seeing_, present_camera_count(masks));
  likelihood_q16.resize(static_cast<std::size_t>(cells));
  // Asked once per camera, not once per cell: cv::Mat::empty is not inlined.
  present_.resize(masks.size());
  for (std::size_t c = 0; c < masks.size(); ++c) present_[c] = !masks[c].empty();
  for (int cell = 0; cell < cells; ++cell) {
    std::uint64_t product = kOneQ16;
    int seeing = 0;
    for (int c = 0; c < cameras; ++c) {
      if (!present_[static_cast<std::size_t>(c)]) continue;
      if (!rectangles.at(c, cell).visible()) continue;
      ++seeing;
      const std::uint64_t fraction_q16 = fractions_q16_[static_cast<std::size_t>(c) * cells + cell];
      product = (product * fraction_q16 + (kOneQ16 / 2)) >> 16;
    }
    likelihood_q16[cell] = seeing >= needed && seeing > 0 ? static_cast<LikelihoodQ16>(product) : 0;
  }
}

}  // namespace handgrid::tracker
