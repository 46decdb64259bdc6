// One output row of the fused scale-space halving and skin lookup: each output pixel is the 2x2
// rounded mean of the input, whose colour's skin bit decides it (0/255). The halved picture is
// never written. Raw pointers, no OpenCV, so the SIMD variants build anywhere.
#pragma once

#include <cstdint>

namespace handgrid::tracker {

// The skin bits of all 2^24 colours laid out by 4x4x4-colour brick: the 6 high bits of each
// channel pick one 64-bit word, the 2 low bits of each its bit. Neighbouring colours (a surface's
// noise) share a word or a cache line, so the 2 MiB table is read where a frame's colours are,
// and a pixel costs one read, without a coarse table in front that sends boundary colours on.
inline constexpr int kColourBrickCount = 1 << 18;

inline std::uint32_t colour_brick(std::uint8_t c0, std::uint8_t c1, std::uint8_t c2) {
  return (std::uint32_t{c0} >> 2) | ((std::uint32_t{c1} >> 2) << 6) |
         ((std::uint32_t{c2} >> 2) << 12);
}
inline std::uint32_t brick_bit(std::uint8_t c0, std::uint8_t c1, std::uint8_t c2) {
  return (c0 & 3u) | ((c1 & 3u) << 2) | ((c2 & 3u) << 4);
}

struct SkinCells {
  const std::uint64_t* bricks;  // kColourBrickCount words, colour channels (c0, c1, c2)
  // Set only when every skin colour (b, g, r) passes red_chroma_gate: the vector BGR rows may
  // then decide blocks of eight failing pixels without the table. The result is the same.
  bool red_chroma_gate = false;
};

// Red is the largest channel and exceeds the smallest by at least an eighth of itself (HSV
// saturation >= 1/8): true of all skin under the built-in model (saturation >= 0.15, hue within
// 60 degrees of red).
inline bool red_chroma_gate(std::uint8_t b, std::uint8_t g, std::uint8_t r) {
  const int smallest = g < b ? g : b;
  return r >= g && r >= b && 8 * (r - smallest) >= r;
}

inline std::uint8_t skin_of(const SkinCells& table, std::uint8_t c0, std::uint8_t c1,
                            std::uint8_t c2) {
  const std::uint64_t word = table.bricks[colour_brick(c0, c1, c2)];
  return static_cast<std::uint8_t>(0u - ((word >> brick_bit(c0, c1, c2)) & 1u));
}

// Means rounding half up, as cv::resize INTER_AREA at half size (and halve_bgr) rounds.
inline std::uint8_t rounded_mean(std::uint8_t a, std::uint8_t b) {
  return static_cast<std::uint8_t>((a + b + 1) >> 1);
}
inline std::uint8_t rounded_mean(std::uint8_t a, std::uint8_t b, std::uint8_t c, std::uint8_t d) {
  return static_cast<std::uint8_t>((a + b + c + d + 2) >> 2);
}

// Y (and BGR) are means of 2x2 pixels, YUYV's U and V means of the two rows' samples. Rows have
// 2 * width input pixels.
// BGR: top/bottom rows of CV_8UC3 pixels; colours (b, g, r).
void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask);
// YUYV: top/bottom rows of Y0 U Y1 V; Y is the mean of four, U and V of two; colours (Y, U, V).
void skin_row_yuyv(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                   const SkinCells& table, std::uint8_t* mask);
// I420: two rows of the Y plane and the one row of U and of V they share; colours (Y, U, V).
void skin_row_i420(const std::uint8_t* y_top, const std::uint8_t* y_bottom, const std::uint8_t* u,
                   const std::uint8_t* v, int width, const SkinCells& table, std::uint8_t* mask);

// Plain one-pixel-at-a-time definitions of the same rows, which the SIMD variants must equal,
// and of the rows without halving, for a picture already at the scale level (an MJPEG frame
// shrunk while decoding): `width` output pixels from `width` input pixels (even for YUYV).
namespace scalar {
void skin_row_yuyv_unhalved(const std::uint8_t* row, int width, const SkinCells& table,
                            std::uint8_t* mask);
void skin_row_i420_unhalved(const std::uint8_t* y, const std::uint8_t* u, const std::uint8_t* v,
                            int width, const SkinCells& table, std::uint8_t* mask);
void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask);
void skin_row_yuyv(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                   const SkinCells& table, std::uint8_t* mask);
void skin_row_i420(const std::uint8_t* y_top, const std::uint8_t* y_bottom, const std::uint8_t* u,
                   const std::uint8_t* v, int width, const SkinCells& table, std::uint8_t* mask);
}  // namespace scalar

#if defined(__x86_64__)
// The BGR row with SSSE3 shuffles, equal to scalar::skin_row_bgr; call only when available().
namespace ssse3 {
bool available();
void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask);
}  // namespace ssse3

// The rows with AVX2 gathers, equal to the scalar ones; call only when available().
namespace avx2 {
bool available();
void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask);
void skin_row_yuyv(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                   const SkinCells& table, std::uint8_t* mask);
void skin_row_i420(const std::uint8_t* y_top, const std::uint8_t* y_bottom, const std::uint8_t* u,
                   const std::uint8_t* v, int width, const SkinCells& table, std::uint8_t* mask);
void skin_row_yuyv_unhalved(const std::uint8_t* row, int width, const SkinCells& table,
                            std::uint8_t* mask);
void skin_row_i420_unhalved(const std::uint8_t* y, const std::uint8_t* u, const std::uint8_t* v,
                            int width, const SkinCells& table, std::uint8_t* mask);
}  // namespace avx2

// The BGR row with AVX-512 (F, BW, VL, VBMI) and BMI2, equal to the scalar one; call only when
// available().
namespace avx512 {
bool available();
void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask);
}  // namespace avx512
#endif

// Which variant skin_row_* runs in this build: "sse2", "neon" or "scalar".
const char* skin_row_variant();

}  // namespace handgrid::tracker
