// The fused scale-space halving and skin segmentation of the integer path: from a full-size
// camera picture in any ImageFormat straight to the 0/255 skin mask at half size. A 32 KiB table of
// 8x8x8-colour cells (it stays in L1) decides most pixels: cells all skin or all not skin by
// SkinLookup (BGR), or by SkinLookup after OpenCV's YUV-to-BGR conversion (YUV). Pixels of mixed
// cells, near the model's boundary, read their exact colour's bit, so the mask is SkinLookup's
// decision on the 2x2 mean (within 1 per channel of the exactly rounded mean).
#pragma once

#include "algorithms/tracker/image_format.hpp"
#include "algorithms/tracker/skin_lookup.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace handgrid::tracker {

class HalvedSkinLookup {
 public:
  // Builds the BGR and the YUV cell tables (a fraction of a second, at start-up).
  explicit HalvedSkinLookup(const SkinLookup& colours);

  // CV_8U mask of size picture_size(image, format) / 2; `image` must satisfy has_layout and have
  // even picture sizes. `mask` is reused when it already has the right size and type.
  void mask_half(const cv::Mat& image, ImageFormat format, cv::Mat& mask) const;
  // The same decision per pixel without halving, for a YUYV or I420 picture that arrives at the
  // scale level already (an MJPEG frame shrunk while decoding): CV_8U mask of picture_size.
  void mask_yuv(const cv::Mat& image, ImageFormat format, cv::Mat& mask) const;

  // Kind per colour cell (halved_skin_rows.hpp's colour_cell: (b, g, r) and (Y, U, V)).
  const std::vector<std::uint8_t>& bgr_cells() const { return bgr_cells_; }
  const std::vector<std::uint8_t>& yuv_cells() const { return yuv_cells_; }

 private:
  std::vector<std::uint8_t> bgr_cells_, yuv_cells_;
  std::vector<std::uint64_t> bgr_colours_, yuv_colours_;
};

}  // namespace handgrid::tracker
