// The fused rows with AVX2, for x86-64 CPUs that have it (chosen at run time). Sixteen output
// pixels a step, as two blocks of eight in the two 128-bit lanes, so that the SSE2 rows' exact
// means and SSSE3 shuffles carry over lane by lane; then the pixels' table words are read by
// vpgatherdd and their bits tested in the same registers: no scalar loop, no branch per block.
// The 2 MiB table is read as 32-bit words: word i >> 5 holds bit i & 31 of the brick index
// i = colour_brick << 6 | brick_bit (the little-endian halves of the 64-bit brick words).
#include "algorithms/tracker/halved_skin_sse2.hpp"

#include <immintrin.h>

namespace handgrid::tracker::avx2 {
namespace {

constexpr int kBlocks_px = 2 * kStep_px;  // output pixels per step

// Lane 0 from `a`, lane 1 from `b` (16 bytes each).
__m256i load_lanes(const std::uint8_t* a, const std::uint8_t* b) {
  return _mm256_loadu2_m128i(reinterpret_cast<const __m128i*>(b),
                             reinterpret_cast<const __m128i*>(a));
}

// exact_mean (halved_skin_sse2.hpp) per lane.
__m256i exact_mean(__m256i x, __m256i y, __m256i odd_xy, __m256i odd_rs) {
  const __m256i too_high =
      _mm256_and_si256(_mm256_and_si256(_mm256_or_si256(odd_xy, odd_rs), _mm256_xor_si256(x, y)),
                       _mm256_set1_epi8(1));
  return _mm256_sub_epi8(_mm256_avg_epu8(x, y), too_high);
}

// brick_index of eight colours c0 | c1 << 8 | c2 << 16, in 7 operations where shifting and masking
// each field takes 13: byte multiply-adds place the high six bits of the channels, (c0 >> 2) << 6
// | (c1 >> 2) << 12 as 16 * ((c0 & 0xFC) + 64 (c1 & 0xFC)) and (c2 >> 2) << 18 as 2^14 * 4 (c2 &
// 0xFC), and the low two bits, (c0 & 3) + 4 (c1 & 3) + 16 (c2 & 3). No sum leaves its field, and
// none exceeds a signed 16-bit lane (at most 16 380) before the word multiply-adds.
__m256i brick_index(__m256i colour) {
  const __m256i high_bits = _mm256_set1_epi32(0xFCFCFC);
  const __m256i high =
      _mm256_maddubs_epi16(_mm256_and_si256(colour, high_bits), _mm256_set1_epi32(0x00044001));
  const __m256i low =
      _mm256_maddubs_epi16(_mm256_andnot_si256(high_bits, colour), _mm256_set1_epi32(0x00100401));
  return _mm256_add_epi32(_mm256_madd_epi16(high, _mm256_set1_epi32(0x40000010)),
                          _mm256_madd_epi16(low, _mm256_set1_epi32(0x00010001)));
}

// 0 or -1 per 32-bit lane: the table's bit of each colour, shifted up to the sign and spread.
__m256i skin_lanes(const SkinCells& table, __m256i colour) {
  const __m256i index = brick_index(colour);
  const __m256i words = _mm256_i32gather_epi32(reinterpret_cast<const int*>(table.bricks),
                                               _mm256_srli_epi32(index, 5), 4);
  const __m256i up_to_sign = _mm256_andnot_si256(index, _mm256_set1_epi32(31));  // 31 - bit
  return _mm256_srai_epi32(_mm256_sllv_epi32(words, up_to_sign), 31);
}

// Sixteen decisions from colours whose lanes hold pixels (0-3 | 8-11) in `first` and (4-7 |
// 12-15) in `second`.
void look_up(const SkinCells& table, __m256i first, __m256i second, std::uint8_t* mask) {
  const __m256i words = _mm256_packs_epi32(skin_lanes(table, first), skin_lanes(table, second));
  const __m256i bytes =
      _mm256_packs_epi16(words, words);  // pixels 0-7 | 8-15 in each lane's low half
  _mm_storeu_si128(reinterpret_cast<__m128i*>(mask),
                   _mm256_castsi256_si128(_mm256_permute4x64_epi64(bytes, 0x08)));
}

}  // namespace

bool available() { return __builtin_cpu_supports("avx2"); }

void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask) {
  const __m256i low_from_0 = _mm256_broadcastsi128_si256(colour_gather(0));
  const __m256i low_from_1 = _mm256_broadcastsi128_si256(colour_gather(-16));
  const __m256i high_from_1 = _mm256_broadcastsi128_si256(colour_gather(24 - 16));
  const __m256i high_from_2 = _mm256_broadcastsi128_si256(colour_gather(24 - 32));
  int x = 0;
  for (; x + kBlocks_px <= width; x += kBlocks_px) {
    // As bgr_means, the second block of eight in lane 1.
    __m256i a[3], odd[3], h[3];
    for (int k = 0; k < 3; ++k) {
      const std::size_t at = 6 * static_cast<std::size_t>(x) + 16 * k;
      const __m256i t_k = load_lanes(top + at, top + at + 48);
      const __m256i b_k = load_lanes(bottom + at, bottom + at + 48);
      a[k] = _mm256_avg_epu8(t_k, b_k);
      odd[k] = _mm256_xor_si256(t_k, b_k);
    }
    const auto right = [](const __m256i* v, int k) {
      return k == 2 ? _mm256_srli_si256(v[2], 3)
                    : _mm256_or_si256(_mm256_srli_si256(v[k], 3), _mm256_slli_si256(v[k + 1], 13));
    };
    for (int k = 0; k < 3; ++k) h[k] = exact_mean(a[k], right(a, k), odd[k], right(odd, k));
    const __m256i low = _mm256_or_si256(_mm256_shuffle_epi8(h[0], low_from_0),
                                        _mm256_shuffle_epi8(h[1], low_from_1));
    const __m256i high = _mm256_or_si256(_mm256_shuffle_epi8(h[1], high_from_1),
                                         _mm256_shuffle_epi8(h[2], high_from_2));
    look_up(table, low, high, mask + x);
  }
  scalar::skin_row_bgr(top + 6 * x, bottom + 6 * x, width - x, table, mask + x);
}

void skin_row_yuyv(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                   const SkinCells& table, std::uint8_t* mask) {
  int x = 0;
  for (; x + kBlocks_px <= width; x += kBlocks_px) {
    // As yuyv_colours, on 32 contiguous bytes: eight pixels per register, four per lane. Y is
    // summed in 16-bit lanes, (Y0 + Y1 of both rows + 2) >> 2, U and V are the rows' pavgb.
    __m256i colour[2];
    const __m256i luma = _mm256_set1_epi32(0x00FF00FF);
    const __m256i chroma_to_1_2 =
        _mm256_setr_epi8(-128, 1, 3, -128, -128, 5, 7, -128, -128, 9, 11, -128, -128, 13, 15, -128,
                         -128, 1, 3, -128, -128, 5, 7, -128, -128, 9, 11, -128, -128, 13, 15, -128);
    for (int k = 0; k < 2; ++k) {
      const std::size_t at = 4 * static_cast<std::size_t>(x) + 32 * k;
      const __m256i t_k = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(top + at));
      const __m256i b_k = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(bottom + at));
      const __m256i sums = _mm256_madd_epi16(
          _mm256_add_epi16(_mm256_and_si256(t_k, luma), _mm256_and_si256(b_k, luma)),
          _mm256_set1_epi16(1));
      const __m256i y = _mm256_srli_epi32(_mm256_add_epi32(sums, _mm256_set1_epi32(2)), 2);
      colour[k] = _mm256_or_si256(y, _mm256_shuffle_epi8(_mm256_avg_epu8(t_k, b_k), chroma_to_1_2));
    }
    // Pixels (0-3 | 4-7) and (8-11 | 12-15); look_up wants (0-3 | 8-11) and (4-7 | 12-15).
    look_up(table, _mm256_permute2x128_si256(colour[0], colour[1], 0x20),
            _mm256_permute2x128_si256(colour[0], colour[1], 0x31), mask + x);
  }
  scalar::skin_row_yuyv(top + 4 * x, bottom + 4 * x, width - x, table, mask + x);
}

void skin_row_i420(const std::uint8_t* y_top, const std::uint8_t* y_bottom, const std::uint8_t* u,
                   const std::uint8_t* v, int width, const SkinCells& table, std::uint8_t* mask) {
  int x = 0;
  for (; x + kBlocks_px <= width; x += kBlocks_px) {
    // 32 luma bytes of each row are the two blocks' 16, one per lane; each mean is the sum of
    // the two rows' horizontal pair sums (pmaddubsw), plus 2, over 4, in a 16-bit lane.
    const __m256i t = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(y_top + 2 * x));
    const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(y_bottom + 2 * x));
    const __m256i ones = _mm256_set1_epi8(1);
    const __m256i y = _mm256_srli_epi16(
        _mm256_add_epi16(
            _mm256_add_epi16(_mm256_maddubs_epi16(t, ones), _mm256_maddubs_epi16(b, ones)),
            _mm256_set1_epi16(2)),
        2);
    const auto chroma = [x](const std::uint8_t* plane) {
      return _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(plane + x)));
    };
    const __m256i yu = _mm256_or_si256(y, _mm256_slli_epi16(chroma(u), 8)), v16 = chroma(v);
    look_up(table, _mm256_unpacklo_epi16(yu, v16), _mm256_unpackhi_epi16(yu, v16), mask + x);
  }
  scalar::skin_row_i420(y_top + 2 * x, y_bottom + 2 * x, u + x, v + x, width - x, table, mask + x);
}

void skin_row_yuyv_unhalved(const std::uint8_t* row, int width, const SkinCells& table,
                            std::uint8_t* mask) {
  int x = 0;
  for (; x + kBlocks_px <= width; x += kBlocks_px) {
    // Per 32-bit lane Y0 U Y1 V of a pixel pair, pairs 0-3 | 4-7: the even pixels' colours
    // Y0 | U << 8 | V << 16 and the odd ones' Y1 | U << 8 | V << 16, interleaved back.
    const __m256i pairs = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(row + 2 * x));
    const __m256i chroma =
        _mm256_or_si256(_mm256_and_si256(pairs, _mm256_set1_epi32(0xFF00)),
                        _mm256_and_si256(_mm256_srli_epi32(pairs, 8), _mm256_set1_epi32(0xFF0000)));
    const __m256i even = _mm256_or_si256(chroma, _mm256_and_si256(pairs, _mm256_set1_epi32(0xFF)));
    const __m256i odd = _mm256_or_si256(
        chroma, _mm256_and_si256(_mm256_srli_epi32(pairs, 16), _mm256_set1_epi32(0xFF)));
    look_up(table, _mm256_unpacklo_epi32(even, odd), _mm256_unpackhi_epi32(even, odd), mask + x);
  }
  scalar::skin_row_yuyv_unhalved(row + 2 * x, width - x, table, mask + x);
}

void skin_row_i420_unhalved(const std::uint8_t* y, const std::uint8_t* u, const std::uint8_t* v,
                            int width, const SkinCells& table, std::uint8_t* mask) {
  int x = 0;
  for (; x + kBlocks_px <= width; x += kBlocks_px) {
    // Each chroma sample serves two pixels: its byte doubled, then widened with the luma.
    const auto chroma = [x](const std::uint8_t* plane) {
      const __m128i samples = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(plane + x / 2));
      return _mm256_cvtepu8_epi16(_mm_unpacklo_epi8(samples, samples));
    };
    const __m256i luma =
        _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(y + x)));
    const __m256i yu = _mm256_or_si256(luma, _mm256_slli_epi16(chroma(u), 8)), v16 = chroma(v);
    look_up(table, _mm256_unpacklo_epi16(yu, v16), _mm256_unpackhi_epi16(yu, v16), mask + x);
  }
  scalar::skin_row_i420_unhalved(y + x, u + x / 2, v + x / 2, width - x, table, mask + x);
}

}  // namespace handgrid::tracker::avx2
