// The BGR row with SSSE3's byte shuffle (pshufb), for x86-64 CPUs that have it (all since 2006;
// chosen at run time, the SSE2 row stays for the rest): the eight output colours are gathered
// from the interleaved means by four shuffles instead of eight scalar reads.
#include "algorithms/tracker/halved_skin_sse2.hpp"

#include <tmmintrin.h>

namespace handgrid::tracker::ssse3 {
bool available() { return __builtin_cpu_supports("ssse3"); }

void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask) {
  // Output pixels 0-3 are bytes 0..20 of the means (h[0] and the start of h[1]), pixels 4-7
  // bytes 24..44 (the rest of h[1] and h[2]).
  const __m128i low_from_0 = colour_gather(0), low_from_1 = colour_gather(-16);
  const __m128i high_from_1 = colour_gather(24 - 16), high_from_2 = colour_gather(24 - 32);
  int x = 0;
  for (; x + kStep_px <= width; x += kStep_px) {
    __m128i h[3];
    bgr_means(top + 6 * x, bottom + 6 * x, h);
    const __m128i low =
        _mm_or_si128(_mm_shuffle_epi8(h[0], low_from_0), _mm_shuffle_epi8(h[1], low_from_1));
    const __m128i high =
        _mm_or_si128(_mm_shuffle_epi8(h[1], high_from_1), _mm_shuffle_epi8(h[2], high_from_2));
    decide_bgr(table, low, high, mask + x);
  }
  scalar::skin_row_bgr(top + 6 * x, bottom + 6 * x, width - x, table, mask + x);
}

}  // namespace handgrid::tracker::ssse3
