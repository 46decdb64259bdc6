// Plain loops, so that the hot path needs neither OpenCV's thread pool nor its per-call buffers:
// the tracker allocates nothing per frame pair.
#include "algorithms/tracker/integer_kernels.hpp"

#include <cstdint>

namespace handgrid::tracker {

void halve_bgr(const cv::Mat& bgr, cv::Mat& half) {
  CV_Assert(bgr.type() == CV_8UC3 && bgr.cols % 2 == 0 && bgr.rows % 2 == 0);
  CV_Assert(bgr.cols <= kMaxHalvingWidth_px);
  half.create(bgr.rows / 2, bgr.cols / 2, CV_8UC3);
  // Vertical pair sums first (contiguous, so vectorised), then horizontal pairs of pixels.
  std::uint16_t column_sums[3 * kMaxHalvingWidth_px];
  const int row_bytes = 3 * bgr.cols;
  for (int y = 0; y < half.rows; ++y) {
    const std::uint8_t* top = bgr.ptr<std::uint8_t>(2 * y);
    const std::uint8_t* bottom = bgr.ptr<std::uint8_t>(2 * y + 1);
    for (int i = 0; i < row_bytes; ++i) {
      column_sums[i] = static_cast<std::uint16_t>(top[i] + bottom[i]);
    }
    std::uint8_t* out = half.ptr<std::uint8_t>(y);
    for (int x = 0; x < half.cols; ++x) {
      const std::uint16_t* pair = column_sums + 6 * x;
      out[3 * x] = static_cast<std::uint8_t>((pair[0] + pair[3] + 2) >> 2);
      out[3 * x + 1] = static_cast<std::uint8_t>((pair[1] + pair[4] + 2) >> 2);
      out[3 * x + 2] = static_cast<std::uint8_t>((pair[2] + pair[5] + 2) >> 2);
    }
  }
}

}  // namespace handgrid::tracker
