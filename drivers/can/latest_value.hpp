// Hands the newest value from one producer thread to one consumer thread; neither ever waits
// for the other (a triple buffer), so an output can never hold up the tracking loop. The same
// scheme as daemon/pipeline/snapshot_buffer.hpp, which drivers may not include.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <type_traits>

namespace handgrid::drivers {

template <typename T>
class LatestValue {
  static_assert(std::is_trivially_copyable_v<T>, "handed over by copy");

 public:
  // Producer side.
  void publish(const T& value) {
    slots_[back_] = value;
    const auto fresh = static_cast<std::uint8_t>(back_ | kFreshBit);
    back_ =
        static_cast<std::uint8_t>(middle_.exchange(fresh, std::memory_order_acq_rel) & kIndexMask);
  }

  // Consumer side: true, with the newest value in `out`, when one was published since the last
  // call that returned true.
  bool take_fresh(T& out) {
    if ((middle_.load(std::memory_order_acquire) & kFreshBit) == 0) return false;
    front_ =
        static_cast<std::uint8_t>(middle_.exchange(front_, std::memory_order_acq_rel) & kIndexMask);
    out = slots_[front_];
    return true;
  }

 private:
  static constexpr std::uint8_t kFreshBit = 0x4;
  static constexpr std::uint8_t kIndexMask = 0x3;
  std::array<T, 3> slots_{};
  std::uint8_t back_ = 0;
  std::atomic<std::uint8_t> middle_{1};
  std::uint8_t front_ = 2;
};

}  // namespace handgrid::drivers
