// SSE2 building blocks of the fused halving and lookup rows, shared by the SSE2 rows and the
// SSSE3 BGR row. Internal linkage on purpose: each including file is compiled for its own
// instruction set, and a shared out-of-line copy could carry SSSE3 code into the SSE2 rows.
#pragma once

#include "algorithms/tracker/halved_skin_rows.hpp"

#include <emmintrin.h>

namespace handgrid::tracker {
namespace {

constexpr int kStep_px = 8;  // output pixels per step

// (p + q + r + s + 2) >> 2 from x = pavgb(p, q), y = pavgb(r, s) and the low bits of p ^ q and
// r ^ s: pavgb(x, y) is one too high exactly when x + y is odd and either pair rounded up.
inline __m128i exact_mean(__m128i x, __m128i y, __m128i odd_xy, __m128i odd_rs) {
  const __m128i too_high = _mm_and_si128(
      _mm_and_si128(_mm_or_si128(odd_xy, odd_rs), _mm_xor_si128(x, y)), _mm_set1_epi8(1));
  return _mm_sub_epi8(_mm_avg_epu8(x, y), too_high);
}

// Per 32-bit lane, colour c0 | c1 << 8 | c2 << 16 to colour_brick << 6 | brick_bit: the six high
// bits of each channel move up to form the word index, the two low bits of each form the bit.
inline __m128i brick_index(__m128i colour) {
  const auto field = [](__m128i v, int bits) { return _mm_and_si128(v, _mm_set1_epi32(bits)); };
  __m128i index = field(_mm_slli_epi32(colour, 4), 0xFC0);                 // c0 high -> 6..11
  index = _mm_or_si128(index, field(_mm_slli_epi32(colour, 2), 0x3F000));  // c1 high -> 12..17
  index = _mm_or_si128(index, field(colour, 0xFC0003));  // c2 high stays, c0 low -> 0..1
  index = _mm_or_si128(index, field(_mm_srli_epi32(colour, 6), 0xC));   // c1 low -> 2..3
  return _mm_or_si128(index, field(_mm_srli_epi32(colour, 12), 0x30));  // c2 low -> 4..5
}

// Eight pixels' decisions from their colours, two registers of four.
inline void look_up_colours(const SkinCells& table, __m128i low, __m128i high, std::uint8_t* mask) {
  alignas(16) std::uint32_t indices[kStep_px];
  _mm_store_si128(reinterpret_cast<__m128i*>(indices), brick_index(low));
  _mm_store_si128(reinterpret_cast<__m128i*>(indices + 4), brick_index(high));
  for (int j = 0; j < kStep_px; ++j) {
    const std::uint32_t i = indices[j];
    mask[j] = static_cast<std::uint8_t>(0u - ((table.bricks[i >> 6] >> (i & 63)) & 1u));
  }
}

// Whether any of eight colours (two registers of four c0 | c1 << 8 | c2 << 16, BGR) passes
// red_chroma_gate, in 16-bit lanes.
inline bool any_passes_red_chroma_gate(__m128i low, __m128i high) {
  const __m128i byte = _mm_set1_epi32(0xFF);
  const __m128i b = _mm_packs_epi32(_mm_and_si128(low, byte), _mm_and_si128(high, byte));
  const __m128i g = _mm_packs_epi32(_mm_and_si128(_mm_srli_epi32(low, 8), byte),
                                    _mm_and_si128(_mm_srli_epi32(high, 8), byte));
  const __m128i r = _mm_packs_epi32(_mm_srli_epi32(low, 16), _mm_srli_epi32(high, 16));
  const __m128i chroma_x8 = _mm_slli_epi16(_mm_sub_epi16(r, _mm_min_epi16(g, b)), 3);
  const __m128i fails = _mm_or_si128(_mm_or_si128(_mm_cmpgt_epi16(g, r), _mm_cmpgt_epi16(b, r)),
                                     _mm_cmpgt_epi16(r, chroma_x8));
  return _mm_movemask_epi8(fails) != 0xFFFF;
}

// The eight decisions, through the gate when the table allows it.
inline void decide_bgr(const SkinCells& table, __m128i low, __m128i high, std::uint8_t* mask) {
  if (table.red_chroma_gate && !any_passes_red_chroma_gate(low, high)) {
    _mm_storel_epi64(reinterpret_cast<__m128i*>(mask), _mm_setzero_si128());
    return;
  }
  look_up_colours(table, low, high, mask);
}

// The exactly rounded 2x2 means of 16 input pixels of two rows (48 bytes each): output pixel j's
// b, g, r at bytes 6j, 6j+1, 6j+2 of h[0..2].
inline void bgr_means(const std::uint8_t* t, const std::uint8_t* b, __m128i h[3]) {
  __m128i a[3], odd[3];
  for (int k = 0; k < 3; ++k) {
    const __m128i t_k = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t + 16 * k));
    const __m128i b_k = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + 16 * k));
    a[k] = _mm_avg_epu8(t_k, b_k);
    odd[k] = _mm_xor_si128(t_k, b_k);
  }
  // Byte i of the right neighbour (i + 3) of the vertical means and of their rounding bits.
  const auto right = [](const __m128i* v, int k) {
    return k == 2 ? _mm_srli_si128(v[2], 3)
                  : _mm_or_si128(_mm_srli_si128(v[k], 3), _mm_slli_si128(v[k + 1], 13));
  };
  for (int k = 0; k < 3; ++k) h[k] = exact_mean(a[k], right(a, k), odd[k], right(odd, k));
}

// Shuffle control for pshufb (SSSE3): lane j (of four) takes bytes first + 6j .. first + 6j + 2
// of a 16-byte register, or zero where those bytes are outside it (-128 selects zero).
inline __m128i colour_gather(int first) {
  alignas(16) signed char control[16];
  for (int j = 0; j < 4; ++j) {
    for (int k = 0; k < 4; ++k) {
      const int byte = first + 6 * j + k;
      control[4 * j + k] = (k < 3 && byte >= 0 && byte < 16) ? static_cast<signed char>(byte)
                                                             : static_cast<signed char>(-128);
    }
  }
  return _mm_load_si128(reinterpret_cast<const __m128i*>(control));
}

// The colours Y | U << 8 | V << 16 of eight output pixels of a YUYV row pair (32 input bytes
// each), two registers of four: Y the mean of four samples, U and V of two.
inline void yuyv_colours(const std::uint8_t* top, const std::uint8_t* bottom, __m128i colour[2]) {
  for (int k = 0; k < 2; ++k) {
    const __m128i t_k = _mm_loadu_si128(reinterpret_cast<const __m128i*>(top + 16 * k));
    const __m128i b_k = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bottom + 16 * k));
    const __m128i a = _mm_avg_epu8(t_k, b_k), odd = _mm_xor_si128(t_k, b_k);
    const __m128i y = exact_mean(a, _mm_srli_epi32(a, 16), odd, _mm_srli_epi32(odd, 16));
    colour[k] = _mm_or_si128(_mm_or_si128(_mm_and_si128(y, _mm_set1_epi32(0xFF)),
                                          _mm_and_si128(a, _mm_set1_epi32(0xFF00))),
                             _mm_and_si128(_mm_srli_epi32(a, 8), _mm_set1_epi32(0xFF0000)));
  }
}

// The mean Y of eight output pixels of an I420 row pair (16 luma bytes each) in 16-bit lanes.
inline __m128i i420_luma(const std::uint8_t* y_top, const std::uint8_t* y_bottom) {
  const __m128i t = _mm_loadu_si128(reinterpret_cast<const __m128i*>(y_top));
  const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(y_bottom));
  const __m128i a = _mm_avg_epu8(t, b), odd = _mm_xor_si128(t, b);
  return _mm_and_si128(exact_mean(a, _mm_srli_epi16(a, 8), odd, _mm_srli_epi16(odd, 8)),
                       _mm_set1_epi16(0x00FF));
}

// Eight bytes of U (or V) in 16-bit lanes.
inline __m128i chroma_lanes(const std::uint8_t* chroma) {
  return _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(chroma)),
                           _mm_setzero_si128());
}

}  // namespace
}  // namespace handgrid::tracker
