// The BGR row with AVX-512 (F, BW, VL and VBMI), for x86-64 CPUs that have them (chosen at run
// time; the AVX2 row stays for the rest). Thirty-two output pixels a step, in three ways cheaper
// per pixel than the AVX2 row, whose BGR step spent most of its instructions on moving bytes:
// - the right neighbour of each input byte (3 bytes on) is loaded again from memory instead of
//   being shifted in across registers;
// - the exact rounding correction takes two ternary-logic operations;
// - one byte permute (vpermt2b) per sixteen pixels collects the interleaved means into colour
//   lanes, and a rotate by the brick index puts each pixel's table bit at bit 0 (rotation counts
//   are taken mod 32), so the test writes a mask register that becomes the 0/255 bytes.
// The table is the same brick table, read as 32-bit words (halved_skin_rows_avx2.cpp).
#include "algorithms/tracker/halved_skin_rows.hpp"

// GCC 12's AVX-512 intrinsics pass _mm512_undefined_epi32() as the unused merge source, which it
// then reports as maybe uninitialized where they are inlined.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

#include <algorithm>
#include <cstddef>
#include <cstring>

namespace handgrid::tracker::avx512 {
namespace {

constexpr int kStep_px = 32;  // output pixels per step, 192 input bytes of each row
constexpr __mmask64 kAll_bytes = ~__mmask64{0};
// The last register's right neighbours would reach 3 bytes past the step, which may be past the
// picture; those bytes only feed means that no output pixel uses.
constexpr __mmask64 kInside_step = kAll_bytes >> 3;

// (p + q + r + s + 2) >> 2 per byte, for p, q at `t`, `b` and r, s at `t + 3`, `b + 3`: the mean
// of the vertical rounded-up means x and y is one too high exactly when x + y is odd and either
// vertical pair rounded up (the identity of halved_skin_sse2.hpp's exact_mean).
__m512i exact_means(const std::uint8_t* t, const std::uint8_t* b, __mmask64 right_inside) {
  const __m512i p = _mm512_loadu_si512(t), q = _mm512_loadu_si512(b);
  const __m512i r = _mm512_maskz_loadu_epi8(right_inside, t + 3);
  const __m512i s = _mm512_maskz_loadu_epi8(right_inside, b + 3);
  const __m512i x = _mm512_avg_epu8(p, q), y = _mm512_avg_epu8(r, s);
  // 0xF6 = A | (B ^ C), 0x60 = A & (B ^ C).
  const __m512i either_rounded = _mm512_ternarylogic_epi32(_mm512_xor_si512(p, q), r, s, 0xF6);
  const __m512i too_high =
      _mm512_and_si512(_mm512_ternarylogic_epi32(either_rounded, x, y, 0x60), _mm512_set1_epi8(1));
  return _mm512_sub_epi8(_mm512_avg_epu8(x, y), too_high);
}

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

// Output pixels per chunk: the candidates' indices and bits of a chunk stay on the stack.
constexpr int kChunk_steps = 8;
constexpr int kChunk_px = kChunk_steps * kStep_px;

}  // namespace

bool available() {
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512vbmi") &&
         __builtin_cpu_supports("bmi2");
}

// A gather costs the same per lane whether the lane is masked or not (AMD Zen 5: about two thirds
// of the row's time went to them), so the row reads the table only for candidates: pixels that
// pass the red-chroma gate when the table allows it (most of a frame does not), else all. Per
// chunk of eight steps: (1) means, brick indices and the gate, the candidates' indices compressed
// into one dense array; (2) a gather per sixteen candidates, their bits packed in order; (3) per
// step, its candidates' bits deposited (pdep) at their pixels' places in the 32-pixel mask.
void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask) {
  // Pixels 0-15 are mean bytes 0..92 (registers 0 and 1), pixels 16-31 bytes 96..188 (1 and 2).
  const __m512i low_pixels = colour_permute(0), high_pixels = colour_permute(96 - 64);
  int x = 0;
  while (x + kStep_px <= width) {
    const int steps = std::min(kChunk_steps, (width - x) / kStep_px);
    alignas(64) std::uint32_t indices[kChunk_px + 16];
    std::uint32_t candidates[kChunk_steps];
    int count = 0;
    for (int step = 0; step < steps; ++step) {
      const std::size_t at = 6 * static_cast<std::size_t>(x + step * kStep_px);
      const __m512i m0 = exact_means(top + at, bottom + at, kAll_bytes);
      const __m512i m1 = exact_means(top + at + 64, bottom + at + 64, kAll_bytes);
      const __m512i m2 = exact_means(top + at + 128, bottom + at + 128, kInside_step);
      const __m512i low = _mm512_maskz_permutex2var_epi8(kColourBytes, m0, low_pixels, m1);
      const __m512i high = _mm512_maskz_permutex2var_epi8(kColourBytes, m1, high_pixels, m2);
      const __mmask16 low_in = table.red_chroma_gate ? red_chroma_gate(low) : 0xFFFF;
      const __mmask16 high_in = table.red_chroma_gate ? red_chroma_gate(high) : 0xFFFF;
      _mm512_storeu_si512(indices + count, _mm512_maskz_compress_epi32(low_in, brick_index(low)));
      count += __builtin_popcount(low_in);
      _mm512_storeu_si512(indices + count, _mm512_maskz_compress_epi32(high_in, brick_index(high)));
      count += __builtin_popcount(high_in);
      candidates[step] = _cvtmask32_u32(_mm512_kunpackw(high_in, low_in));
    }
    // The last gather's lanes past `count` read word 0; their bits are never deposited.
    _mm512_storeu_si512(indices + count, _mm512_setzero_si512());
    alignas(64) std::uint16_t bits[kChunk_px / 16 + 8] = {};
    for (int i = 0; i < count; i += 16) {
      bits[i / 16] = skin_bits(table, _mm512_load_si512(indices + i));
    }
    const auto* stream = reinterpret_cast<const std::uint8_t*>(bits);
    int read = 0;
    for (int step = 0; step < steps; ++step) {
      std::uint64_t next;
      std::memcpy(&next, stream + read / 8, sizeof next);
      const int n = __builtin_popcount(candidates[step]);
      const auto own =
          static_cast<std::uint32_t>((next >> (read % 8)) & ((std::uint64_t{1} << n) - 1));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(mask + x + step * kStep_px),
                          _mm256_movm_epi8(_pdep_u32(own, candidates[step])));
      read += n;
    }
    x += steps * kStep_px;
  }
  scalar::skin_row_bgr(top + 6 * x, bottom + 6 * x, width - x, table, mask + x);
}

}  // namespace handgrid::tracker::avx512
