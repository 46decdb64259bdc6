// Triple buffer: the tracking loop publishes a snapshot and readers (outputs, console) take the
// latest one. Neither side ever waits for the other and no reader sees a half-written snapshot.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <type_traits>

namespace handgrid::daemon {

template <typename T>
class SnapshotBuffer {
  static_assert(std::is_trivially_copyable_v<T>, "snapshots are plain data");

 public:
  // Writer side: fill next(), then publish(). Single writer.
  T& next() { return slots_[back_]; }
  void publish() {
    const std::uint8_t fresh = static_cast<std::uint8_t>(back_ | kFreshBit);
    back_ =
        static_cast<std::uint8_t>(middle_.exchange(fresh, std::memory_order_acq_rel) & kIndexMask);
  }

  // Reader side: the most recent published snapshot. Single reader.
  const T& latest() {
    if (middle_.load(std::memory_order_acquire) & kFreshBit) {
      front_ = static_cast<std::uint8_t>(middle_.exchange(front_, std::memory_order_acq_rel) &
                                         kIndexMask);
    }
    return slots_[front_];
  }

 private:
  static constexpr std::uint8_t kFreshBit = 0x4;
  static constexpr std::uint8_t kIndexMask = 0x3;
  std::array<T, 3> slots_{};
  std::uint8_t back_ = 0;
  std::atomic<std::uint8_t> middle_{1};
  std::uint8_t front_ = 2;
};

}  // namespace handgrid::daemon
