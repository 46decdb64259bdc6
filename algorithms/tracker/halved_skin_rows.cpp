// SSE2 (every x86-64) and NEON (every AArch64) variants of the fused rows, eight output pixels a
// step: the exactly rounded means and the cell indices are computed in vector registers, then one
// table read per pixel (SSE2 has no gather). Row tails, and other targets, use the scalar rows.
#include "algorithms/tracker/halved_skin_rows.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#elif defined(__ARM_NEON)
#include <arm_neon.h>
#endif

namespace handgrid::tracker {
namespace {

constexpr int kStep_px = 8;

// Eight pixels' cells; channel(j, k) gives channel k of pixel j for the mixed cells.
template <class Channel>
void look_up(const std::uint16_t* cell_of, int stride, const SkinCells& table, std::uint8_t* mask,
             Channel channel) {
  for (int j = 0; j < kStep_px; ++j) {
    const std::uint16_t cell = cell_of[stride * j];
    // Both answers, then a select: mixed cells are too frequent on noisy surfaces near the
    // model's boundary for a branch to predict.
    const std::uint8_t kind = table.cells[cell];
    const std::uint32_t colour =
        channel(j, 0) | (std::uint32_t{channel(j, 1)} << 8) | (std::uint32_t{channel(j, 2)} << 16);
    const std::uint8_t exact =
        static_cast<std::uint8_t>(0u - ((table.colours[colour >> 6] >> (colour & 63)) & 1u));
    mask[j] = kind == kMixedCell ? exact : kind;
  }
}

}  // namespace

#if defined(__SSE2__)

const char* skin_row_variant() { return "sse2"; }

namespace {

// (p + q + r + s + 2) >> 2 from x = pavgb(p, q), y = pavgb(r, s) and the low bits of p ^ q and
// r ^ s: pavgb(x, y) is one too high exactly when x + y is odd and either pair rounded up.
__m128i exact_mean(__m128i x, __m128i y, __m128i odd_xy, __m128i odd_rs) {
  const __m128i too_high = _mm_and_si128(
      _mm_and_si128(_mm_or_si128(odd_xy, odd_rs), _mm_xor_si128(x, y)), _mm_set1_epi8(1));
  return _mm_sub_epi8(_mm_avg_epu8(x, y), too_high);
}

}  // namespace

void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask) {
  const __m128i high5 = _mm_set1_epi8(static_cast<char>(0xF8));
  const __m128i c0_bits = _mm_set1_epi16(0x001F), c1_bits = _mm_set1_epi16(0x03E0);
  const __m128i low_byte = _mm_set1_epi16(0x00F8);
  alignas(16) std::uint16_t cell_of[24];
  int x = 0;
  for (; x + kStep_px <= width; x += kStep_px) {
    // 48 bytes of each row: 16 input pixels, 8 output pixels; b, g, r of output pixel j end up
    // at bytes 6j, 6j+1, 6j+2 of the horizontally averaged stream h.
    const std::uint8_t* t = top + 6 * x;
    const std::uint8_t* b = bottom + 6 * x;
    __m128i a[3], odd[3], h[3];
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
    for (int k = 0; k < 3; ++k) {
      h[k] = exact_mean(a[k], right(a, k), odd[k], right(odd, k));
    }
    // As 16-bit lanes, lane 3j holds b | g << 8 and lane 3j+1 holds r in its low byte.
    __m128i bg[3], r[3];
    for (int k = 0; k < 3; ++k) {
      const __m128i m = _mm_and_si128(h[k], high5);
      bg[k] = _mm_or_si128(_mm_and_si128(_mm_srli_epi16(m, 3), c0_bits),
                           _mm_and_si128(_mm_srli_epi16(m, 6), c1_bits));
      r[k] = _mm_slli_epi16(_mm_and_si128(m, low_byte), 7);
    }
    // Move r one lane down, onto b and g.
    r[0] = _mm_or_si128(_mm_srli_si128(r[0], 2), _mm_slli_si128(r[1], 14));
    r[1] = _mm_or_si128(_mm_srli_si128(r[1], 2), _mm_slli_si128(r[2], 14));
    r[2] = _mm_srli_si128(r[2], 2);
    for (int k = 0; k < 3; ++k) {
      _mm_store_si128(reinterpret_cast<__m128i*>(cell_of + 8 * k), _mm_or_si128(bg[k], r[k]));
    }
    alignas(16) std::uint8_t means[48];
    for (int k = 0; k < 3; ++k) _mm_store_si128(reinterpret_cast<__m128i*>(means + 16 * k), h[k]);
    look_up(cell_of, 3, table, mask + x, [&](int j, int k) { return means[6 * j + k]; });
  }
  scalar::skin_row_bgr(top + 6 * x, bottom + 6 * x, width - x, table, mask + x);
}

void skin_row_yuyv(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                   const SkinCells& table, std::uint8_t* mask) {
  const __m128i c0_bits = _mm_set1_epi32(0x001F), c1_bits = _mm_set1_epi32(0x03E0);
  const __m128i c2_bits = _mm_set1_epi32(0x7C00);
  alignas(16) std::uint16_t cell_of[8];
  int x = 0;
  for (; x + kStep_px <= width; x += kStep_px) {
    // One 32-bit lane per output pixel: Y0 U Y1 V.
    __m128i cell[2];
    alignas(16) std::uint8_t means[32], y_means[32];
    for (int k = 0; k < 2; ++k) {
      const __m128i t_k = _mm_loadu_si128(reinterpret_cast<const __m128i*>(top + 4 * x + 16 * k));
      const __m128i b_k =
          _mm_loadu_si128(reinterpret_cast<const __m128i*>(bottom + 4 * x + 16 * k));
      const __m128i a = _mm_avg_epu8(t_k, b_k), odd = _mm_xor_si128(t_k, b_k);
      const __m128i y = exact_mean(a, _mm_srli_epi32(a, 16), odd, _mm_srli_epi32(odd, 16));
      _mm_store_si128(reinterpret_cast<__m128i*>(means + 16 * k), a);
      _mm_store_si128(reinterpret_cast<__m128i*>(y_means + 16 * k), y);
      cell[k] = _mm_or_si128(_mm_and_si128(_mm_srli_epi32(y, 3), c0_bits),
                             _mm_or_si128(_mm_and_si128(_mm_srli_epi32(a, 6), c1_bits),
                                          _mm_and_si128(_mm_srli_epi32(a, 17), c2_bits)));
    }
    _mm_store_si128(reinterpret_cast<__m128i*>(cell_of), _mm_packs_epi32(cell[0], cell[1]));
    look_up(cell_of, 1, table, mask + x,
            [&](int j, int k) { return k == 0 ? y_means[4 * j] : means[4 * j + 2 * k - 1]; });
  }
  scalar::skin_row_yuyv(top + 4 * x, bottom + 4 * x, width - x, table, mask + x);
}

void skin_row_i420(const std::uint8_t* y_top, const std::uint8_t* y_bottom, const std::uint8_t* u,
                   const std::uint8_t* v, int width, const SkinCells& table, std::uint8_t* mask) {
  const __m128i low_byte = _mm_set1_epi16(0x00FF), high5 = _mm_set1_epi16(0x00F8);
  const __m128i zero = _mm_setzero_si128();
  alignas(16) std::uint16_t cell_of[8];
  int x = 0;
  for (; x + kStep_px <= width; x += kStep_px) {
    const __m128i t = _mm_loadu_si128(reinterpret_cast<const __m128i*>(y_top + 2 * x));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(y_bottom + 2 * x));
    const __m128i a = _mm_avg_epu8(t, b), odd = _mm_xor_si128(t, b);
    const __m128i y =
        _mm_and_si128(exact_mean(a, _mm_srli_epi16(a, 8), odd, _mm_srli_epi16(odd, 8)), low_byte);
    const __m128i u16 =
        _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(u + x)), zero);
    const __m128i v16 =
        _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(v + x)), zero);
    const __m128i cell = _mm_or_si128(_mm_srli_epi16(y, 3),
                                      _mm_or_si128(_mm_slli_epi16(_mm_and_si128(u16, high5), 2),
                                                   _mm_slli_epi16(_mm_and_si128(v16, high5), 7)));
    _mm_store_si128(reinterpret_cast<__m128i*>(cell_of), cell);
    alignas(16) std::uint16_t y_means[8];
    _mm_store_si128(reinterpret_cast<__m128i*>(y_means), y);
    look_up(cell_of, 1, table, mask + x, [&](int j, int k) {
      return k == 0 ? static_cast<std::uint8_t>(y_means[j]) : (k == 1 ? u : v)[x + j];
    });
  }
  scalar::skin_row_i420(y_top + 2 * x, y_bottom + 2 * x, u + x, v + x, width - x, table, mask + x);
}

#elif defined(__ARM_NEON)

const char* skin_row_variant() { return "neon"; }

namespace {

// Cell indices of eight pixels' three channels.
uint16x8_t cells_of(uint8x8_t c0, uint8x8_t c1, uint8x8_t c2) {
  const uint16x8_t q0 = vmovl_u8(vshr_n_u8(c0, 3));
  const uint16x8_t q1 = vshlq_n_u16(vmovl_u8(vshr_n_u8(c1, 3)), 5);
  const uint16x8_t q2 = vshlq_n_u16(vmovl_u8(vshr_n_u8(c2, 3)), 10);
  return vorrq_u16(q0, vorrq_u16(q1, q2));
}

}  // namespace

void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask) {
  std::uint16_t cell_of[8];
  int x = 0;
  for (; x + kStep_px <= width; x += kStep_px) {
    const uint8x16x3_t t = vld3q_u8(top + 6 * x), b = vld3q_u8(bottom + 6 * x);
    uint8x8_t c[3];
    for (int k = 0; k < 3; ++k) {
      c[k] = vrshrn_n_u16(vaddq_u16(vpaddlq_u8(t.val[k]), vpaddlq_u8(b.val[k])), 2);
    }
    vst1q_u16(cell_of, cells_of(c[0], c[1], c[2]));
    std::uint8_t means[3][8];
    for (int k = 0; k < 3; ++k) vst1_u8(means[k], c[k]);
    look_up(cell_of, 1, table, mask + x, [&](int j, int k) { return means[k][j]; });
  }
  scalar::skin_row_bgr(top + 6 * x, bottom + 6 * x, width - x, table, mask + x);
}

void skin_row_yuyv(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                   const SkinCells& table, std::uint8_t* mask) {
  std::uint16_t cell_of[8];
  int x = 0;
  for (; x + kStep_px <= width; x += kStep_px) {
    const uint8x8x4_t t = vld4_u8(top + 4 * x), b = vld4_u8(bottom + 4 * x);
    const uint8x8_t y =
        vrshrn_n_u16(vaddq_u16(vaddl_u8(t.val[0], t.val[2]), vaddl_u8(b.val[0], b.val[2])), 2);
    const uint8x8_t u = vrhadd_u8(t.val[1], b.val[1]), v = vrhadd_u8(t.val[3], b.val[3]);
    vst1q_u16(cell_of, cells_of(y, u, v));
    std::uint8_t means[3][8];
    vst1_u8(means[0], y);
    vst1_u8(means[1], u);
    vst1_u8(means[2], v);
    look_up(cell_of, 1, table, mask + x, [&](int j, int k) { return means[k][j]; });
  }
  scalar::skin_row_yuyv(top + 4 * x, bottom + 4 * x, width - x, table, mask + x);
}

void skin_row_i420(const std::uint8_t* y_top, const std::uint8_t* y_bottom, const std::uint8_t* u,
                   const std::uint8_t* v, int width, const SkinCells& table, std::uint8_t* mask) {
  std::uint16_t cell_of[8];
  int x = 0;
  for (; x + kStep_px <= width; x += kStep_px) {
    const uint8x8x2_t t = vld2_u8(y_top + 2 * x), b = vld2_u8(y_bottom + 2 * x);
    const uint8x8_t y =
        vrshrn_n_u16(vaddq_u16(vaddl_u8(t.val[0], t.val[1]), vaddl_u8(b.val[0], b.val[1])), 2);
    vst1q_u16(cell_of, cells_of(y, vld1_u8(u + x), vld1_u8(v + x)));
    std::uint8_t y_means[8];
    vst1_u8(y_means, y);
    look_up(cell_of, 1, table, mask + x,
            [&](int j, int k) { return k == 0 ? y_means[j] : (k == 1 ? u : v)[x + j]; });
  }
  scalar::skin_row_i420(y_top + 2 * x, y_bottom + 2 * x, u + x, v + x, width - x, table, mask + x);
}

#else

const char* skin_row_variant() { return "scalar"; }

void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask) {
  scalar::skin_row_bgr(top, bottom, width, table, mask);
}
void skin_row_yuyv(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                   const SkinCells& table, std::uint8_t* mask) {
  scalar::skin_row_yuyv(top, bottom, width, table, mask);
}
void skin_row_i420(const std::uint8_t* y_top, const std::uint8_t* y_bottom, const std::uint8_t* u,
                   const std::uint8_t* v, int width, const SkinCells& table, std::uint8_t* mask) {
  scalar::skin_row_i420(y_top, y_bottom, u, v, width, table, mask);
}

#endif

}  // namespace handgrid::tracker
