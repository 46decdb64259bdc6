// An in-memory CanBus for the host tests of the CAN output: records what is sent, hands out
// frames the test queues, and can pretend to be full, down or unopenable. Thread-safe, so a
// test may watch it while the output's own thread runs.
#pragma once

#include "drivers/can/can_bus.hpp"

#include <deque>
#include <mutex>
#include <vector>

namespace handgrid::drivers::testing {

class FakeCanBus final : public CanBus {
 public:
  std::string name() const override { return "fake0"; }
  bool reopen() override {
    const std::lock_guard lock(mutex_);
    ++reopen_calls_;
    if (state_ == CanLinkState::down && can_open_) state_ = CanLinkState::error_active;
    return state_ != CanLinkState::down;
  }
  int poll_fd() const override { return -1; }
  CanSendResult send(const CanFrame& frame) override {
    const std::lock_guard lock(mutex_);
    if (state_ == CanLinkState::down) return CanSendResult::down;
    if (full_) return CanSendResult::queue_full;
    sent_.push_back(frame);
    return CanSendResult::sent;
  }
  std::optional<CanFrame> receive() override {
    const std::lock_guard lock(mutex_);
    if (incoming_.empty()) return std::nullopt;
    CanFrame frame = incoming_.front();
    incoming_.pop_front();
    return frame;
  }
  CanLinkState link_state() const override {
    const std::lock_guard lock(mutex_);
    return state_;
  }
  const CanBusCounters& counters() const override { return counters_; }
  const std::string& last_error() const override { return last_error_; }

  // Test side.
  void set_full(bool value) {
    const std::lock_guard lock(mutex_);
    full_ = value;
  }
  void set_can_open(bool value) {
    const std::lock_guard lock(mutex_);
    can_open_ = value;
  }
  void go_down() {
    const std::lock_guard lock(mutex_);
    state_ = CanLinkState::down;
  }
  void queue_incoming(const CanFrame& frame) {
    const std::lock_guard lock(mutex_);
    incoming_.push_back(frame);
  }
  std::vector<CanFrame> take_sent() {
    const std::lock_guard lock(mutex_);
    std::vector<CanFrame> out;
    out.swap(sent_);
    return out;
  }
  int reopens() const {
    const std::lock_guard lock(mutex_);
    return reopen_calls_;
  }

 private:
  mutable std::mutex mutex_;
  bool full_ = false;
  bool can_open_ = true;
  int reopen_calls_ = 0;
  CanLinkState state_ = CanLinkState::down;
  std::deque<CanFrame> incoming_;
  std::vector<CanFrame> sent_;
  CanBusCounters counters_;
  std::string last_error_;
};

}  // namespace handgrid::drivers::testing
