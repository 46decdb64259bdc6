// A bounded hand-off between a producer thread and the tracking loop. For live cameras the
// oldest entry goes when it is full: the newest frame is the one worth having, and a slow
// consumer must never make a capture thread wait. A source that is not live (a replay at full
// speed) waits instead, so that no recorded frame is lost. Its slots are allocated once: pushing
// and popping move entries in and out and never allocate.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

namespace handgrid::daemon {

enum class WhenFull { drop_oldest, wait };

template <typename T>
class FrameQueue {
 public:
  explicit FrameQueue(std::size_t capacity) : slots_(capacity) {}

  // Moves `value` in. When a full queue drops its oldest entry and `displaced` is given, that
  // entry is moved there, so that the producer can reuse its buffers. Returns false only when
  // the queue was closed while a waiting push was blocked.
  bool push(T value, WhenFull when_full, T* displaced = nullptr) {
    {
      std::unique_lock lock(mutex_);
      if (when_full == WhenFull::wait) {
        space_.wait(lock, [&] { return count_ < slots_.size() || closed_; });
        if (closed_) return false;
      }
      if (count_ == slots_.size()) {
        if (displaced) *displaced = std::move(slots_[head_]);
        head_ = (head_ + 1) % slots_.size();
        --count_;
        ++dropped_;
      }
      slots_[(head_ + count_) % slots_.size()] = std::move(value);
      ++count_;
    }
    ready_.notify_one();
    return true;
  }

  std::optional<T> pop_for(std::chrono::milliseconds timeout) {
    std::optional<T> value;
    {
      std::unique_lock lock(mutex_);
      if (!ready_.wait_for(lock, timeout, [&] { return count_ > 0 || closed_; })) {
        return std::nullopt;
      }
      if (count_ == 0) return std::nullopt;
      value = std::move(slots_[head_]);
      head_ = (head_ + 1) % slots_.size();
      --count_;
    }
    space_.notify_one();
    return value;
  }

  // Wakes every waiting producer and consumer for good; later pops return what is left.
  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
    space_.notify_all();
  }

  bool empty() const {
    std::lock_guard lock(mutex_);
    return count_ == 0;
  }

  std::uint64_t dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::condition_variable space_;
  std::vector<T> slots_;  // a ring: count_ entries from head_
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::uint64_t dropped_ = 0;
  bool closed_ = false;
};

}  // namespace handgrid::daemon
