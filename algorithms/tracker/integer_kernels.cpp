// Plain loops, so that the hot path needs neither OpenCV's thread pool nor its per-call buffers:
// the tracker allocates nothing per frame pair.
#include "algorithms/tracker/integer_kernels.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>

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

namespace {

bool row_is_empty(const std::uint8_t* row, int width) {
  std::uint8_t any = 0;
  for (int x = 0; x < width; ++x) any |= row[x];
  return any == 0;
}

// The integral rows of image rows [first, last) into integral rows first + 1 .. last, given that
// integral row `first` is zero (no pixel above `first`).
void integral_band(const cv::Mat& image, int first, int last, cv::Mat& integral) {
#if defined(__x86_64__)
  // OpenCV's own integer integral is vectorised for x86 (3-4x the portable rows on the
  // development machine) and writes into the sized view without allocating; its first row of
  // zeros is integral row `first`.
  cv::Mat band = integral.rowRange(first, last + 1);
  const std::uint8_t* const data = band.data;
  cv::integral(image.rowRange(first, last), band, CV_32S);
  CV_Assert(band.data == data);
#else
  for (int y = first; y < last; ++y) {
    integral_row(image.ptr<std::uint8_t>(y), image.cols, integral.ptr<std::int32_t>(y),
                 integral.ptr<std::int32_t>(y + 1));
  }
#endif
}

}  // namespace

void integral_u8(const cv::Mat& image, cv::Mat& integral) {
  CV_Assert(image.type() == CV_8UC1);
  integral.create(image.rows + 1, image.cols + 1, CV_32S);
  CV_Assert(integral.isContinuous());
  // A skin mask is mostly empty: above its first skin row the integral is zero, below its last
  // one each row repeats the one above, and neither needs the prefix sums.
  int first = 0, last = image.rows;
  while (first < last && row_is_empty(image.ptr<std::uint8_t>(first), image.cols)) ++first;
  while (last > first && row_is_empty(image.ptr<std::uint8_t>(last - 1), image.cols)) --last;
  std::int32_t* const top = integral.ptr<std::int32_t>(0);
  std::fill(top, top + static_cast<std::size_t>(first + 1) * integral.cols, 0);
  if (last > first) integral_band(image, first, last, integral);
  const std::int32_t* const band_end = integral.ptr<std::int32_t>(last);
  for (int y = last + 1; y <= image.rows; ++y) {
    std::copy(band_end, band_end + integral.cols, integral.ptr<std::int32_t>(y));
  }
}

RectangleCorners rectangle_corners(int x0, int y0, int x1, int y1, int integral_cols) {
  return {y0 * integral_cols + x0, y0 * integral_cols + x1, y1 * integral_cols + x0,
          y1 * integral_cols + x1};
}

namespace portable {

void integral_row(const std::uint8_t* pixels, int width, const std::int32_t* above,
                  std::int32_t* out) {
  // Unsigned, so that sums past 2^31 wrap as defined rather than overflow.
  std::uint32_t running = 0;
  out[0] = 0;
  for (int x = 0; x < width; ++x) {
    running += pixels[x];
    out[x + 1] = static_cast<std::int32_t>(static_cast<std::uint32_t>(above[x + 1]) + running);
  }
}

void skin_fractions_q16(const std::int32_t* integral, const RectangleCorners* corners,
                        const std::uint64_t* reciprocals, int count, std::uint32_t* fractions_q16) {
  const auto* at = reinterpret_cast<const std::uint32_t*>(integral);
  for (int i = 0; i < count; ++i) {
    const RectangleCorners& c = corners[i];
    const std::uint32_t sum =
        at[c.bottom_right] - at[c.top_right] - at[c.bottom_left] + at[c.top_left];
    const std::uint64_t fraction = (std::uint64_t{sum} * reciprocals[i] + (1u << 23)) >> 24;
    fractions_q16[i] = static_cast<std::uint32_t>(std::min<std::uint64_t>(fraction, 1u << 16));
  }
}

}  // namespace portable

#if !defined(__ARM_NEON)

const char* integer_kernel_variant() { return "portable"; }

void integral_row(const std::uint8_t* pixels, int width, const std::int32_t* above,
                  std::int32_t* out) {
  portable::integral_row(pixels, width, above, out);
}

void skin_fractions_q16(const std::int32_t* integral, const RectangleCorners* corners,
                        const std::uint64_t* reciprocals, int count, std::uint32_t* fractions_q16) {
  portable::skin_fractions_q16(integral, corners, reciprocals, count, fractions_q16);
}

#endif

}  // namespace handgrid::tracker
