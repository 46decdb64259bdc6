// The per-cell likelihood in integers: skin fractions and their product over cameras in Q16
// (unsigned, 65536 = 1), from integer integral images of the skin masks. Agrees with the float
// OccupancyLikelihood within 2^-16 per camera factor.
#pragma once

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
  // Per rectangle (camera-major), 2^40 / (255 * area): the skin fraction in Q16 is then
  // (0/255-mask sum * reciprocal) >> 24, rounded, without a division per cell. Built on the first
  // compute.
  void build_reciprocals(const ScreenRectangles& rectangles);

  int min_cameras_seeing_;
  std::vector<cv::Mat> integrals_;
  const ScreenRectangles* reciprocals_of_ = nullptr;
  std::vector<std::uint64_t> reciprocals_;
};

}  // namespace handgrid::tracker
