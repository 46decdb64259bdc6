// The BGR row with AVX-512 (F, BW, VL and VBMI), for x86-64 CPUs that have them (chosen at run
// time; the AVX2 row stays for the rest). Thirty-two output pixels a step, in three ways cheaper
// per pixel than the AVX2 row, whose BGR step spent most of its instructions on moving bytes:
// - byte permutes (vpermt2b) collect the rows' vertical means and rounding bits of each output
//   pixel's left and right input pixels straight into colour lanes, so the horizontal means are
//   formed only for the bytes that are used, with no shifts across registers;
// - the exact rounding correction takes two ternary-logic operations;
// - a rotate by the brick index puts each pixel's table bit at bit 0 (rotation counts are taken
//   mod 32), so the test writes a mask register that becomes the 0/255 bytes.
// The table is the same brick table, read as 32-bit words (halved_skin_rows_avx2.cpp).
#include "algorithms/tracker/halved_skin_rows.hpp"

// GCC 12's AVX-512 intrinsics pass _mm512_undefined_epi32() as the unused merge source, which it
// then reports as maybe uninitialized where they are inlined.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

#include <cstddef>

namespace handgrid::tracker::avx512 {
namespace {

constexpr int kStep_px = 32;  // output pixels per step, 192 input bytes of each row

// vpermt2b control: dword lane j takes bytes first + 6j .. first + 6j + 2 of the 128 bytes of two
// registers (byte 3 is zeroed by the mask kColourBytes).
__m512i colour_permute(int first) {
  alignas(64) std::uint8_t control[64];
  for (int j = 0; j < 16; ++j) {
    for (int k = 0; k < 4; ++k) control[4 * j + k] = static_cast<std::uint8_t>(first + 6 * j + k);
  }
  return _mm512_load_si512(control);
}
constexpr __mmask64 kColourBytes = 0x7777777777777777;

// The byte permutes of a step: its pixels 0-15 are bytes 0..92 of the first two of its three
// registers per row, pixels 16-31 bytes 96..188 of the last two; each output pixel's left input
// pixel starts at byte 6j, its right one at 6j + 3.
struct StepPermutes {
  __m512i low_left = colour_permute(0), low_right = colour_permute(3);
  __m512i high_left = colour_permute(96 - 64), high_right = colour_permute(99 - 64);
};

// The colours b | g << 8 | r << 16 (exactly rounded 2x2 means) of a step's sixteen pixels from
// the rows' vertical rounded-up means x and their rounding bits odd = top ^ bottom, in the
// registers (v0, v1) that hold them: the mean of the left and right vertical means is one too
// high exactly when their sum is odd and either vertical pair rounded up (the identity of
// halved_skin_sse2.hpp's exact_mean).
__m512i colours(__m512i x0, __m512i x1, __m512i odd0, __m512i odd1, __m512i left, __m512i right) {
  const __m512i lx = _mm512_maskz_permutex2var_epi8(kColourBytes, x0, left, x1);
  const __m512i rx = _mm512_maskz_permutex2var_epi8(kColourBytes, x0, right, x1);
  const __m512i lo = _mm512_maskz_permutex2var_epi8(kColourBytes, odd0, left, odd1);
  const __m512i ro = _mm512_maskz_permutex2var_epi8(kColourBytes, odd0, right, odd1);
  // 0xA8 = (A | B) & C, 0x60 = A & (B ^ C).
  const __m512i either_rounded = _mm512_ternarylogic_epi32(lo, ro, _mm512_set1_epi8(1), 0xA8);
  const __m512i too_high = _mm512_ternarylogic_epi32(either_rounded, lx, rx, 0x60);
  return _mm512_sub_epi8(_mm512_avg_epu8(lx, rx), too_high);
}

// brick_index of sixteen colours c0 | c1 << 8 | c2 << 16, as the AVX2 row forms it.
__m512i brick_index(__m512i colour) {
  const __m512i high_bits = _mm512_set1_epi32(0xFCFCFC);
  const __m512i high =
      _mm512_maddubs_epi16(_mm512_and_si512(colour, high_bits), _mm512_set1_epi32(0x00044001));
  const __m512i low =
      _mm512_maddubs_epi16(_mm512_andnot_si512(high_bits, colour), _mm512_set1_epi32(0x00100401));
  return _mm512_add_epi32(_mm512_madd_epi16(high, _mm512_set1_epi32(0x40000010)),
                          _mm512_madd_epi16(low, _mm512_set1_epi32(0x00010001)));
}

// The brick table bits of sixteen brick indices, one mask bit each.
__mmask16 skin_bits(const SkinCells& table, __m512i index) {
  const __m512i words = _mm512_i32gather_epi32(_mm512_srli_epi32(index, 5), table.bricks, 4);
  return _mm512_test_epi32_mask(_mm512_rorv_epi32(words, index), _mm512_set1_epi32(1));
}

// red_chroma_gate of sixteen colours b | g << 8 | r << 16, one mask bit each.
__mmask16 red_chroma_gate(__m512i colour) {
  const __m512i byte = _mm512_set1_epi32(0xFF);
  const __m512i b = _mm512_and_si512(colour, byte);
  const __m512i g = _mm512_and_si512(_mm512_srli_epi32(colour, 8), byte);
  const __m512i r = _mm512_srli_epi32(colour, 16);
  const __mmask16 red_largest = _mm512_cmpge_epu32_mask(r, _mm512_max_epu32(g, b));
  const __m512i chroma_x8 = _mm512_slli_epi32(_mm512_sub_epi32(r, _mm512_min_epu32(g, b)), 3);
  return _mm512_mask_cmpge_epu32_mask(red_largest, chroma_x8, r);
}

// The decisions of 32 colours (pixels 0-15 in `low`, 16-31 in `high`) under the red-chroma gate.
std::uint32_t gated_skin_bits(const SkinCells& table, __m512i low, __m512i high) {
  const __mmask16 low_in = red_chroma_gate(low), high_in = red_chroma_gate(high);
  const std::uint32_t in = _cvtmask32_u32(_mm512_kunpackw(high_in, low_in));
  if (in == 0) return 0;
  // Lanes past the candidates hold index 0, a valid read whose bit is masked off.
  const __m512i low_index = _mm512_maskz_compress_epi32(low_in, brick_index(low));
  const __m512i high_index = _mm512_maskz_compress_epi32(high_in, brick_index(high));
  const int low_n = __builtin_popcount(low_in), high_n = __builtin_popcount(high_in);
  const std::uint32_t high_lanes = (1u << high_n) - 1;  // high_n <= 16
  std::uint32_t skin;
  if (low_n + high_n <= 16) {
    const __m512i both = _mm512_mask_expand_epi32(low_index, high_lanes << low_n, high_index);
    skin = skin_bits(table, both) & ((1u << (low_n + high_n)) - 1);
  } else {
    skin = (skin_bits(table, low_index) & ((1u << low_n) - 1)) |
           ((skin_bits(table, high_index) & high_lanes) << low_n);
  }
  return _pdep_u32(skin, in);
}

}  // namespace

bool available() {
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512vbmi") &&
         __builtin_cpu_supports("bmi2");
}

// A gather costs the same per lane whether the lane is masked or not (AMD Zen 5: about two thirds
// of the row's time went to them), so when the table allows the red-chroma gate the row reads it
// only for candidates, the pixels that pass the gate (a fifth of the simulated frames): a step's
// candidates are compressed into one register when at most sixteen (one gather instead of two),
// steps without any skip the table, and the bits are deposited (pdep) back at their pixels.
void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask) {
  const StepPermutes permutes;
  int x = 0;
  for (; x + kStep_px <= width; x += kStep_px) {
    const std::size_t at = 6 * static_cast<std::size_t>(x);
    __m512i vertical[3], odd[3];
    for (int k = 0; k < 3; ++k) {
      const __m512i t = _mm512_loadu_si512(top + at + 64 * k);
      const __m512i b = _mm512_loadu_si512(bottom + at + 64 * k);
      vertical[k] = _mm512_avg_epu8(t, b);
      odd[k] = _mm512_xor_si512(t, b);
    }
    const __m512i low =
        colours(vertical[0], vertical[1], odd[0], odd[1], permutes.low_left, permutes.low_right);
    const __m512i high =
        colours(vertical[1], vertical[2], odd[1], odd[2], permutes.high_left, permutes.high_right);
    std::uint32_t skin;
    if (!table.red_chroma_gate) {
      skin = skin_bits(table, brick_index(low)) |
             (std::uint32_t{skin_bits(table, brick_index(high))} << 16);
    } else {
      skin = gated_skin_bits(table, low, high);
    }
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(mask + x), _mm256_movm_epi8(skin));
  }
  scalar::skin_row_bgr(top + 6 * x, bottom + 6 * x, width - x, table, mask + x);
}

}  // namespace handgrid::tracker::avx512
