// Integer image kernels of the tracker's hot path, each equal to the OpenCV call it replaces:
// the 2x2 halving, the integral image of a skin mask and the Q16 skin fractions of rectangles
// read from it. The row and rectangle kernels take raw pointers; where the compiler targets NEON
// (every AArch64 CPU) they run as NEON (integer_kernels_neon.cpp), elsewhere as the portable
// definitions below, which the NEON ones equal bit for bit (tests/arm64).
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

namespace handgrid::tracker {

inline constexpr int kMaxHalvingWidth_px = 4096;

// Halves a CV_8UC3 image of even width (at most kMaxHalvingWidth_px) and height by 2x2 box
// averaging, rounding half up: the same pixels as cv::resize(..., INTER_AREA) to half size. `half`
// is reused when sized.
void halve_bgr(const cv::Mat& bgr, cv::Mat& half);

// One row of an integral image in cv::integral's layout: out[0] = 0 and, for x < width,
// out[x + 1] = above[x + 1] + pixels[0] + ... + pixels[x] (modulo 2^32), where `above` is the
// integral row before it.
void integral_row(const std::uint8_t* pixels, int width, const std::int32_t* above,
                  std::int32_t* out);

// The integral image of a CV_8UC1 image: (rows + 1) x (cols + 1) CV_32S, continuous, equal to
// cv::integral(image, integral, CV_32S). `integral` is reused when sized. The empty rows above
// the first and below the last non-zero row are filled and copied; the rows between them are
// cv::integral on x86-64, which OpenCV vectorises there, and integral_row elsewhere.
void integral_u8(const cv::Mat& image, cv::Mat& integral);

// A rectangle [x0, x1) x [y0, y1) as the element offsets of its four corners in a continuous
// integral image of `integral_cols` columns: its pixel sum is
// I[bottom_right] - I[top_right] - I[bottom_left] + I[top_left].
struct RectangleCorners {
  std::int32_t top_left = 0;
  std::int32_t top_right = 0;
  std::int32_t bottom_left = 0;
  std::int32_t bottom_right = 0;
};
RectangleCorners rectangle_corners(int x0, int y0, int x1, int y1, int integral_cols);

// fractions_q16[i] = min(2^16, (sum_i * reciprocals[i] + 2^23) >> 24) in 64-bit unsigned
// arithmetic, where sum_i is rectangle i's pixel sum (unsigned 32-bit) in `integral`: with
// reciprocals 2^40 / (255 * area), the skin fraction of a 0/255 mask in Q16, rounded.
void skin_fractions_q16(const std::int32_t* integral, const RectangleCorners* corners,
                        const std::uint64_t* reciprocals, int count, std::uint32_t* fractions_q16);

// The plain definitions the vector variants must equal.
namespace portable {
void integral_row(const std::uint8_t* pixels, int width, const std::int32_t* above,
                  std::int32_t* out);
void skin_fractions_q16(const std::int32_t* integral, const RectangleCorners* corners,
                        const std::uint64_t* reciprocals, int count, std::uint32_t* fractions_q16);
}  // namespace portable

// Which variant integral_row and skin_fractions_q16 run in this build: "neon" or "portable".
const char* integer_kernel_variant();

}  // namespace handgrid::tracker
