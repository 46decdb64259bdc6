// The skin decision of every 24-bit BGR colour, precomputed from a SkinModel and threshold: the
// per-pixel path becomes one bit lookup instead of an HSV conversion and a histogram read.
#pragma once

#include "algorithms/tracker/skin_model.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace handgrid::tracker {

class SkinLookup {
 public:
  // Converts all 2^24 colours once (a fraction of a second at start-up); 2 MiB of bits.
  SkinLookup(const SkinModel& model, float threshold);

  bool is_skin(std::uint8_t b, std::uint8_t g, std::uint8_t r) const {
    const std::uint32_t colour = (std::uint32_t{b} << 16) | (std::uint32_t{g} << 8) | r;
    return (bits_[colour >> 6] >> (colour & 63)) & 1u;
  }

  // CV_8U 0/255 mask of a CV_8UC3 BGR image, equal to SkinModel::skin_mask with the same
  // threshold; `mask` is reused when it already has the right size and type.
  void mask_bgr(const cv::Mat& bgr, cv::Mat& mask) const;

 private:
  std::vector<std::uint64_t> bits_;
};

}  // namespace handgrid::tracker
