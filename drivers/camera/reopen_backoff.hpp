// How long to wait before the next attempt to reopen a lost camera: doubling from a short first
// delay to a ceiling, so an unplugged camera costs a few open() calls a minute, and a replugged
// one is back within seconds.
#pragma once

#include <algorithm>
#include <chrono>

namespace handgrid::drivers {

class ReopenBackoff {
 public:
  explicit ReopenBackoff(std::chrono::milliseconds first = std::chrono::milliseconds(250),
                         std::chrono::milliseconds ceiling = std::chrono::milliseconds(8000))
      : first_(first), ceiling_(ceiling), next_(first) {}

  // The delay before this attempt; each call doubles the following one, up to the ceiling.
  std::chrono::milliseconds next_delay() {
    const auto delay = next_;
    next_ = std::min(next_ * 2, ceiling_);
    return delay;
  }
  // After a successful reopen the next loss starts again from the first delay.
  void reset() { next_ = first_; }

 private:
  std::chrono::milliseconds first_, ceiling_, next_;
};

}  // namespace handgrid::drivers
