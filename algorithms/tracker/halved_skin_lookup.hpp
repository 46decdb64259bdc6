// The fused scale-space halving and skin segmentation of the integer path: from a full-size
// camera picture in any ImageFormat straight to the 0/255 skin mask at half size. Every pixel
// reads its 2x2 mean colour's bit in a table of all 2^24 colours laid out in 4x4x4-colour bricks
// (halved_skin_rows.hpp): SkinLookup's decision (BGR), or SkinLookup's after OpenCV's YUV-to-BGR
// conversion (YUV). The mask is SkinLookup's decision on the exactly rounded 2x2 mean.
#pragma once

#include "algorithms/tracker/halved_skin_rows.hpp"
#include "algorithms/tracker/image_format.hpp"
#include "algorithms/tracker/skin_lookup.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace handgrid::tracker {

class HalvedSkinLookup {
 public:
  // Builds the BGR and the YUV tables, 2 MiB each (a fraction of a second, at start-up).
  explicit HalvedSkinLookup(const SkinLookup& colours);

  // CV_8U mask of size picture_size(image, format) / 2; `image` must satisfy has_layout and have
  // even picture sizes. `mask` is reused when it already has the right size and type.
  void mask_half(const cv::Mat& image, ImageFormat format, cv::Mat& mask) const;
  // The same decision per pixel without halving, for a YUYV or I420 picture that arrives at the
  // scale level already (an MJPEG frame shrunk while decoding): CV_8U mask of picture_size.
  void mask_yuv(const cv::Mat& image, ImageFormat format, cv::Mat& mask) const;

  // The rows this CPU runs for `format`: "avx512" (BGR), "avx2", "ssse3" (BGR), else
  // skin_row_variant().
  const char* row_variant(ImageFormat format) const {
    return format == ImageFormat::bgr ? bgr_row_variant_ : yuv_row_variant_;
  }

 private:
  // Whether every BGR skin colour passes red_chroma_gate (halved_skin_rows.hpp), so that blocks
  // failing it skip the table; declared before the tables, whose building decides it.
  bool bgr_red_chroma_gate_ = true;
  std::vector<std::uint64_t> bgr_bricks_, yuv_bricks_;
  using PackedRow = void (*)(const std::uint8_t*, const std::uint8_t*, int, const SkinCells&,
                             std::uint8_t*);
  PackedRow bgr_row_, yuyv_row_;
  void (*i420_row_)(const std::uint8_t*, const std::uint8_t*, const std::uint8_t*,
                    const std::uint8_t*, int, const SkinCells&, std::uint8_t*);
  void (*yuyv_unhalved_row_)(const std::uint8_t*, int, const SkinCells&, std::uint8_t*);
  void (*i420_unhalved_row_)(const std::uint8_t*, const std::uint8_t*, const std::uint8_t*, int,
                             const SkinCells&, std::uint8_t*);
  const char *bgr_row_variant_, *yuv_row_variant_;
};

}  // namespace handgrid::tracker
