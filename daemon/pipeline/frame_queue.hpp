// A bounded hand-off between a producer thread and the tracking loop. For live cameras the
// oldest entry goes when it is full: the newest frame is the one worth having, and a slow
// consumer must never make a capture thread wait. A source that is not live (a replay at full
// speed) waits instead, so that no recorded frame is lost.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>

namespace handgrid::daemon {

enum class WhenFull { drop_oldest, wait };

template <typename T>
class FrameQueue {
 public:
  explicit FrameQueue(std::size_t capacity) : capacity_(capacity) {}

  // Returns false only when the queue was closed while a waiting push was blocked.
  bool push(T value, WhenFull when_full) {
    {
      std::unique_lock lock(mutex_);
      if (when_full == WhenFull::wait) {
        space_.wait(lock, [&] { return items_.size() < capacity_ || closed_; });
        if (closed_) return false;
      } else if (items_.size() >= capacity_) {
        items_.pop_front();
        ++dropped_;
      }
      items_.push_back(std::move(value));
    }
    ready_.notify_one();
    return true;
  }

  std::optional<T> pop_for(std::chrono::milliseconds timeout) {
    std::optional<T> value;
    {
      std::unique_lock lock(mutex_);
      if (!ready_.wait_for(lock, timeout, [&] { return !items_.empty() || closed_; })) {
        return std::nullopt;
      }
      if (items_.empty()) return std::nullopt;
      value = std::move(items_.front());
      items_.pop_front();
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

  std::uint64_t dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::condition_variable space_;
  std::deque<T> items_;
  std::uint64_t dropped_ = 0;
  bool closed_ = false;
};

}  // namespace handgrid::daemon
