// NEON variants of the integral row and the Q16 skin fractions (every AArch64 core has NEON).
// The integral row's prefix sums take three shifted adds per eight pixels instead of a serial
// chain; the fractions' 64-bit products are formed from 32x32-bit multiplies, since NEON has no
// 64-bit multiply: sum * r = sum * r_low + (sum * r_high) << 32 modulo 2^64, as the portable code.
// The rectangle corners are read one by one (NEON has no gather). Empty without NEON (an
// aarch64 build with -mcpu=...+nosimd, for measuring the portable code).
#include "algorithms/tracker/integer_kernels.hpp"

#if defined(__ARM_NEON)
#include <arm_neon.h>

namespace handgrid::tracker {

const char* integer_kernel_variant() { return "neon"; }

namespace {

// Inclusive prefix sums of eight 16-bit lanes (no lane exceeds 8 * 255).
uint16x8_t prefix_sums(uint16x8_t v) {
  const uint16x8_t zero = vdupq_n_u16(0);
  v = vaddq_u16(v, vextq_u16(zero, v, 7));
  v = vaddq_u16(v, vextq_u16(zero, v, 6));
  return vaddq_u16(v, vextq_u16(zero, v, 4));
}

// Sixteen pixels of the row from x on: writes their integral values and returns the running sum
// after them in every lane.
inline uint32x4_t integral_step(const std::uint8_t* pixels, const std::uint32_t* above,
                                std::uint32_t* out, uint32x4_t running) {
  const uint8x16_t p = vld1q_u8(pixels);
  const uint16x8_t low = prefix_sums(vmovl_u8(vget_low_u8(p)));
  const uint16x8_t high = prefix_sums(vmovl_high_u8(p));
  const uint32x4_t s0 = vaddw_u16(running, vget_low_u16(low));
  const uint32x4_t s1 = vaddw_high_u16(running, low);
  running = vdupq_laneq_u32(s1, 3);
  const uint32x4_t s2 = vaddw_u16(running, vget_low_u16(high));
  const uint32x4_t s3 = vaddw_high_u16(running, high);
  vst1q_u32(out, vaddq_u32(vld1q_u32(above), s0));
  vst1q_u32(out + 4, vaddq_u32(vld1q_u32(above + 4), s1));
  vst1q_u32(out + 8, vaddq_u32(vld1q_u32(above + 8), s2));
  vst1q_u32(out + 12, vaddq_u32(vld1q_u32(above + 12), s3));
  return vdupq_laneq_u32(s3, 3);
}

}  // namespace

void integral_row(const std::uint8_t* pixels, int width, const std::int32_t* above,
                  std::int32_t* out) {
  const auto* above_u = reinterpret_cast<const std::uint32_t*>(above + 1);
  auto* out_u = reinterpret_cast<std::uint32_t*>(out + 1);
  out[0] = 0;
  uint32x4_t running = vdupq_n_u32(0);
  int x = 0;
  // Two steps per iteration: the loop's own instructions were a tenth of a step's.
  for (; x + 32 <= width; x += 32) {
    running = integral_step(pixels + x, above_u + x, out_u + x, running);
    running = integral_step(pixels + x + 16, above_u + x + 16, out_u + x + 16, running);
  }
  for (; x + 16 <= width; x += 16) {
    running = integral_step(pixels + x, above_u + x, out_u + x, running);
  }
  std::uint32_t tail = vgetq_lane_u32(running, 0);
  for (; x < width; ++x) {
    tail += pixels[x];
    out_u[x] = above_u[x] + tail;
  }
}

void skin_fractions_q16(const std::int32_t* integral, const RectangleCorners* corners,
                        const std::uint64_t* reciprocals, int count, std::uint32_t* fractions_q16) {
  const auto* at = reinterpret_cast<const std::uint32_t*>(integral);
  const uint64x2_t half_unit = vdupq_n_u64(1u << 23);
  const uint64x2_t one_q16 = vdupq_n_u64(1u << 16);
  int i = 0;
  for (; i + 4 <= count; i += 4) {
    alignas(16) std::uint32_t sums[4];
    for (int j = 0; j < 4; ++j) {
      const RectangleCorners& c = corners[i + j];
      sums[j] = at[c.bottom_right] - at[c.top_right] - at[c.bottom_left] + at[c.top_left];
    }
    const uint32x4_t sum = vld1q_u32(sums);
    // The four reciprocals' low and high 32-bit halves, de-interleaved by one load.
    const uint32x4x2_t r = vld2q_u32(reinterpret_cast<const std::uint32_t*>(reciprocals + i));
    const uint32x4_t high_products = vmulq_u32(sum, r.val[1]);
    uint64x2_t p0 = vmull_u32(vget_low_u32(sum), vget_low_u32(r.val[0]));
    uint64x2_t p1 = vmull_high_u32(sum, r.val[0]);
    p0 = vaddq_u64(p0, vshll_n_u32(vget_low_u32(high_products), 32));
    p1 = vaddq_u64(p1, vshll_high_n_u32(high_products, 32));
    p0 = vshrq_n_u64(vaddq_u64(p0, half_unit), 24);
    p1 = vshrq_n_u64(vaddq_u64(p1, half_unit), 24);
    p0 = vbslq_u64(vcgtq_u64(p0, one_q16), one_q16, p0);
    p1 = vbslq_u64(vcgtq_u64(p1, one_q16), one_q16, p1);
    vst1q_u32(fractions_q16 + i, vcombine_u32(vmovn_u64(p0), vmovn_u64(p1)));
  }
  portable::skin_fractions_q16(integral, corners + i, reciprocals + i, count - i,
                               fractions_q16 + i);
}

}  // namespace handgrid::tracker
#endif
