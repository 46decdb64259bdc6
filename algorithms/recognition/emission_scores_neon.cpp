// NEON quadratic forms, four feature dimensions a step. NEON has no 64-bit multiply, so each
// product d^2 * w (d^2 below 2^35, w below 2^32) is formed from 32x32-bit multiplies of d^2's
// halves: d^2 * w = low(d^2) * w + (high(d^2) * w) << 32 modulo 2^64, which is the portable
// 64-bit product whenever that one does not overflow. Empty without NEON (+nosimd builds).
#include "algorithms/recognition/emission_scores.hpp"

#if defined(__ARM_NEON)
#include <arm_neon.h>

namespace handgrid::recognition {

const char* quadratic_forms_variant() { return "neon"; }

void quadratic_forms(const std::int32_t* xq, const std::int32_t* means,
                     const std::uint32_t* weights, int dimension, int states,
                     std::int64_t* quadratic) {
  for (int i = 0; i < states; ++i) {
    const std::int32_t* m = means + static_cast<std::size_t>(i) * dimension;
    const std::uint32_t* w = weights + static_cast<std::size_t>(i) * dimension;
    uint64x2_t sum = vdupq_n_u64(0);
    int k = 0;
    for (; k + 4 <= dimension; k += 4) {
      const int32x4_t diff = vsubq_s32(vld1q_s32(xq + k), vld1q_s32(m + k));
      const uint32x4_t square_low_high_0 =
          vreinterpretq_u32_s64(vmull_s32(vget_low_s32(diff), vget_low_s32(diff)));
      const uint32x4_t square_low_high_1 = vreinterpretq_u32_s64(vmull_high_s32(diff, diff));
      const uint32x4_t square_low = vuzp1q_u32(square_low_high_0, square_low_high_1);
      const uint32x4_t square_high = vuzp2q_u32(square_low_high_0, square_low_high_1);
      const uint32x4_t weight = vld1q_u32(w + k);
      const uint32x4_t high_products = vmulq_u32(square_high, weight);
      sum = vaddq_u64(sum, vmull_u32(vget_low_u32(square_low), vget_low_u32(weight)));
      sum = vaddq_u64(sum, vmull_high_u32(square_low, weight));
      sum = vaddq_u64(sum, vshll_n_u32(vget_low_u32(high_products), 32));
      sum = vaddq_u64(sum, vshll_high_n_u32(high_products, 32));
    }
    std::uint64_t total = vaddvq_u64(sum);
    for (; k < dimension; ++k) {
      const std::int64_t diff = std::int64_t{xq[k]} - m[k];
      total += static_cast<std::uint64_t>(diff * diff) * w[k];
    }
    quadratic[i] = static_cast<std::int64_t>(total);
  }
}

}  // namespace handgrid::recognition
#endif
