// The per-cell likelihood in integers: skin fractions and their product over cameras in Q16
// (unsigned, 65536 = 1), from integer integral images of the skin masks. Agrees with the float
// OccupancyLikelihood within 2^-16 per camera factor.
#pragma once

#include "algorithms/tracker/integer_kernels.hpp"
#include "algorithms/tracker/screen_rectangles.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace handgrid::tracker {

using LikelihoodQ16 = std::uint32_t;
inline constexpr LikelihoodQ16 kOneQ16 = 1u << 16;

class OccupancyLikelihoodQ16 {
 public:
  // Same rule as OccupancyLikelihood for cells seen by fewer than min_cameras_seeing cameras.
  explicit OccupancyLikelihoodQ16(int min_cameras_seeing = 2);

  // `masks`: one CV_8U 0/255 mask per camera at the rectangles' scale level, empty for a camera
  // absent from this frame set (as OccupancyLikelihood). Buffers are reused.
  void compute(const ScreenRectangles& rectangles, const std::vector<cv::Mat>& masks,
               std::vector<LikelihoodQ16>& likelihood_q16);

  // CV_32S integral images (cv::integral layout) of the last compute()'s masks.
  const std::vector<cv::Mat>& mask_integrals() const { return integrals_; }

 private:
  // Per rectangle (camera-major), its corners in the integral image and 2^40 / (255 * area):
  // the skin fraction in Q16 is then (0/255-mask sum * reciprocal) >> 24, rounded, without a
  // division per cell. Built on the first compute with these rectangles.
  void build_cell_tables(const ScreenRectangles& rectangles);

  int min_cameras_seeing_;
  std::vector<cv::Mat> integrals_;
  const ScreenRectangles* tables_of_ = nullptr;
  std::vector<RectangleCorners> corners_;
  std::vector<std::uint64_t> reciprocals_;
  std::vector<std::uint32_t> fractions_q16_;  // camera-major, rewritten by every compute
  std::vector<std::uint8_t> present_;         // per camera: a mask in this compute's frame set
};

}  // namespace handgrid::tracker
