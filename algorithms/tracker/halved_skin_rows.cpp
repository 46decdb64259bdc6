// SSE2 (every x86-64) and NEON (every AArch64) variants of the fused rows, eight output pixels a
// step: the exactly rounded means are computed in vector registers, then one table read per pixel
// (SSE2 has no gather). Row tails, and other targets, use the scalar rows.
#include "algorithms/tracker/halved_skin_rows.hpp"

#include <cstring>

#if defined(__SSE2__)
#include "algorithms/tracker/halved_skin_sse2.hpp"
#elif defined(__ARM_NEON)
#include <arm_neon.h>
#endif

namespace handgrid::tracker {
#if defined(__SSE2__)

const char* skin_row_variant() { return "sse2"; }

void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask) {
  int x = 0;
  for (; x + kStep_px <= width; x += kStep_px) {
    __m128i h[3];
    bgr_means(top + 6 * x, bottom + 6 * x, h);
    alignas(16) std::uint8_t means[48];
    for (int k = 0; k < 3; ++k) _mm_store_si128(reinterpret_cast<__m128i*>(means + 16 * k), h[k]);
    // Pixel j's b, g, r are bytes 6j..6j+2: one unaligned 32-bit read each (SSE2 cannot
    // shuffle bytes), the fourth byte masked off below.
    alignas(16) std::uint32_t colours[kStep_px];
    for (int j = 0; j < kStep_px; ++j) std::memcpy(&colours[j], means + 6 * j, 4);
    const __m128i bgr_bytes = _mm_set1_epi32(0xFFFFFF);
    decide_bgr(
        table, _mm_and_si128(_mm_load_si128(reinterpret_cast<const __m128i*>(colours)), bgr_bytes),
        _mm_and_si128(_mm_load_si128(reinterpret_cast<const __m128i*>(colours + 4)), bgr_bytes),
        mask + x);
  }
  scalar::skin_row_bgr(top + 6 * x, bottom + 6 * x, width - x, table, mask + x);
}

void skin_row_yuyv(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                   const SkinCells& table, std::uint8_t* mask) {
  int x = 0;
  for (; x + kStep_px <= width; x += kStep_px) {
    __m128i colour[2];
    yuyv_colours(top + 4 * x, bottom + 4 * x, colour);
    look_up_colours(table, colour[0], colour[1], mask + x);
  }
  scalar::skin_row_yuyv(top + 4 * x, bottom + 4 * x, width - x, table, mask + x);
}

void skin_row_i420(const std::uint8_t* y_top, const std::uint8_t* y_bottom, const std::uint8_t* u,
                   const std::uint8_t* v, int width, const SkinCells& table, std::uint8_t* mask) {
  int x = 0;
  for (; x + kStep_px <= width; x += kStep_px) {
    const __m128i y = i420_luma(y_top + 2 * x, y_bottom + 2 * x);
    // 16-bit lanes Y | U << 8, then 32-bit colours with V above.
    const __m128i u16 = chroma_lanes(u + x), v16 = chroma_lanes(v + x);
    const __m128i yu = _mm_or_si128(y, _mm_slli_epi16(u16, 8));
    look_up_colours(table, _mm_unpacklo_epi16(yu, v16), _mm_unpackhi_epi16(yu, v16), mask + x);
  }
  scalar::skin_row_i420(y_top + 2 * x, y_bottom + 2 * x, u + x, v + x, width - x, table, mask + x);
}

#elif defined(__ARM_NEON)

const char* skin_row_variant() { return "neon"; }

namespace {

constexpr int kStep_px = 8;

// Eight pixels' decisions from their colour channels. The brick index and bit of each pixel are
// formed in vector lanes, as colour_brick << 6 | brick_bit; only the word read (NEON has no
// gather) and the bit test stay scalar.
void look_up(const SkinCells& table, uint8x8_t c0, uint8x8_t c1, uint8x8_t c2, std::uint8_t* mask) {
  const uint8x8_t bit = vand_u8(vsli_n_u8(c0, vsli_n_u8(c1, c2, 2), 2), vdup_n_u8(63));
  const uint16x8_t low = vorrq_u16(vshll_n_u8(vshr_n_u8(c0, 2), 6), vmovl_u8(bit));
  const uint16x8_t high = vorrq_u16(vmovl_u8(vshr_n_u8(c1, 2)), vshll_n_u8(vshr_n_u8(c2, 2), 6));
  std::uint32_t indices[kStep_px];
  vst1q_u32(indices, vorrq_u32(vmovl_u16(vget_low_u16(low)), vshll_n_u16(vget_low_u16(high), 12)));
  vst1q_u32(indices + 4,
            vorrq_u32(vmovl_u16(vget_high_u16(low)), vshll_n_u16(vget_high_u16(high), 12)));
  for (int j = 0; j < kStep_px; ++j) {
    const std::uint32_t i = indices[j];
    mask[j] = static_cast<std::uint8_t>(0u - ((table.bricks[i >> 6] >> (i & 63)) & 1u));
  }
}

// Whether any of eight BGR means passes red_chroma_gate. Where red is not the largest channel
// the wrapped difference does not matter: that lane fails already.
bool any_passes_red_chroma_gate(uint8x8_t b, uint8x8_t g, uint8x8_t r) {
  const uint8x8_t red_largest = vand_u8(vcge_u8(r, g), vcge_u8(r, b));
  const uint16x8_t chroma_x8 = vshll_n_u8(vsub_u8(r, vmin_u8(g, b)), 3);
  const uint8x8_t chromatic = vmovn_u16(vcgeq_u16(chroma_x8, vmovl_u8(r)));
  return vget_lane_u64(vreinterpret_u64_u8(vand_u8(red_largest, chromatic)), 0) != 0;
}

}  // namespace

void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask) {
  int x = 0;
  for (; x + kStep_px <= width; x += kStep_px) {
    const uint8x16x3_t t = vld3q_u8(top + 6 * x), b = vld3q_u8(bottom + 6 * x);
    uint8x8_t c[3];
    for (int k = 0; k < 3; ++k) {
      c[k] = vrshrn_n_u16(vaddq_u16(vpaddlq_u8(t.val[k]), vpaddlq_u8(b.val[k])), 2);
    }
    if (table.red_chroma_gate && !any_passes_red_chroma_gate(c[0], c[1], c[2])) {
      vst1_u8(mask + x, vdup_n_u8(0));
      continue;
    }
    look_up(table, c[0], c[1], c[2], mask + x);
  }
  scalar::skin_row_bgr(top + 6 * x, bottom + 6 * x, width - x, table, mask + x);
}

void skin_row_yuyv(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                   const SkinCells& table, std::uint8_t* mask) {
  int x = 0;
  for (; x + kStep_px <= width; x += kStep_px) {
    const uint8x8x4_t t = vld4_u8(top + 4 * x), b = vld4_u8(bottom + 4 * x);
    const uint8x8_t y =
        vrshrn_n_u16(vaddq_u16(vaddl_u8(t.val[0], t.val[2]), vaddl_u8(b.val[0], b.val[2])), 2);
    const uint8x8_t u = vrhadd_u8(t.val[1], b.val[1]), v = vrhadd_u8(t.val[3], b.val[3]);
    look_up(table, y, u, v, mask + x);
  }
  scalar::skin_row_yuyv(top + 4 * x, bottom + 4 * x, width - x, table, mask + x);
}

void skin_row_i420(const std::uint8_t* y_top, const std::uint8_t* y_bottom, const std::uint8_t* u,
                   const std::uint8_t* v, int width, const SkinCells& table, std::uint8_t* mask) {
  int x = 0;
  for (; x + kStep_px <= width; x += kStep_px) {
    const uint8x8x2_t t = vld2_u8(y_top + 2 * x), b = vld2_u8(y_bottom + 2 * x);
    const uint8x8_t y =
        vrshrn_n_u16(vaddq_u16(vaddl_u8(t.val[0], t.val[1]), vaddl_u8(b.val[0], b.val[1])), 2);
    look_up(table, y, vld1_u8(u + x), vld1_u8(v + x), mask + x);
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
