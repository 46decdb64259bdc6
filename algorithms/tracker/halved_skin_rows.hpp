// One output row of the fused scale-space halving and skin lookup: each output pixel is the 2x2
// rounded mean of the input, reduced to a 15-bit colour cell that indexes a 0/255 table. The
// halved picture is never written. Raw pointers, no OpenCV, so the SIMD variants build anywhere.
#pragma once

#include <cstdint>

namespace handgrid::tracker {

// Cells of 8x8x8 colours: channel c0 in bits 0-4, c1 in 5-9, c2 in 10-14.
inline constexpr int kColourCellCount = 1 << 15;

inline std::uint16_t colour_cell(std::uint8_t c0, std::uint8_t c1, std::uint8_t c2) {
  return static_cast<std::uint16_t>((c0 >> 3) | ((c1 >> 3) << 5) | ((c2 >> 3) << 10));
}

// A cell whose colours are not all of one kind: its pixels are decided by their exact colour.
inline constexpr std::uint8_t kMixedCell = 1;

struct SkinCells {
  const std::uint8_t* cells;     // kColourCellCount entries: 0, 255 or kMixedCell
  const std::uint64_t* colours;  // 2^24 skin bits, colour c0 | c1 << 8 | c2 << 16
};

inline std::uint8_t skin_of(const SkinCells& table, std::uint16_t cell, std::uint8_t c0,
                            std::uint8_t c1, std::uint8_t c2) {
  const std::uint8_t kind = table.cells[cell];
  if (kind != kMixedCell) return kind;
  const std::uint32_t colour = c0 | (std::uint32_t{c1} << 8) | (std::uint32_t{c2} << 16);
  return (table.colours[colour >> 6] >> (colour & 63)) & 1u ? 255 : 0;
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
// BGR: top/bottom rows of CV_8UC3 pixels; cells indexed by (b, g, r).
void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask);
// YUYV: top/bottom rows of Y0 U Y1 V; Y is the mean of four, U and V of two; cells by (Y, U, V).
void skin_row_yuyv(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                   const SkinCells& table, std::uint8_t* mask);
// I420: two rows of the Y plane and the one row of U and of V they share; cells by (Y, U, V).
void skin_row_i420(const std::uint8_t* y_top, const std::uint8_t* y_bottom, const std::uint8_t* u,
                   const std::uint8_t* v, int width, const SkinCells& table, std::uint8_t* mask);

// Plain one-pixel-at-a-time definitions of the same rows, which the SIMD variants must equal.
namespace scalar {
void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask);
void skin_row_yuyv(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                   const SkinCells& table, std::uint8_t* mask);
void skin_row_i420(const std::uint8_t* y_top, const std::uint8_t* y_bottom, const std::uint8_t* u,
                   const std::uint8_t* v, int width, const SkinCells& table, std::uint8_t* mask);
}  // namespace scalar

// Which variant skin_row_* runs in this build: "sse2", "neon" or "scalar".
const char* skin_row_variant();

}  // namespace handgrid::tracker
