// Wall-clock pace and deadlines of tests, stretched under emulation: multiplied by
// HANDGRID_TEST_TIME_SCALE (1 when unset or below 1). The aarch64 test preset sets it, since
// qemu-aarch64 runs our code and OpenCV's some fifty to a hundred times slower than natively; a
// native run keeps every deadline as written.
#pragma once

#include <chrono>
#include <cstdlib>

namespace handgrid::test {

inline int time_scale() {
  const char* text = std::getenv("HANDGRID_TEST_TIME_SCALE");
  const int scale = text ? std::atoi(text) : 1;
  return scale > 1 ? scale : 1;
}

template <class Rep, class Period>
std::chrono::duration<Rep, Period> scaled(std::chrono::duration<Rep, Period> native) {
  return native * time_scale();
}

}  // namespace handgrid::test
