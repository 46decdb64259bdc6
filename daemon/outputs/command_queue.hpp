// Controller commands from the outputs' threads to the outputs runner. submit() never waits
// for the runner: the lock is held for a push, and a full queue drops its oldest command.
#pragma once

#include "drivers/outputs/appliance_state.hpp"

#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

namespace handgrid::daemon {

class CommandQueue : public drivers::ControllerCommandSink {
 public:
  static constexpr std::size_t kCapacity = 256;

  void submit(const drivers::ControllerCommand& command) override {
    std::lock_guard lock(mutex_);
    if (queue_.size() == kCapacity) {
      queue_.pop_front();
      ++dropped_;
    }
    queue_.push_back(command);
  }
  // Everything queued since the last call, oldest first.
  std::vector<drivers::ControllerCommand> take() {
    std::lock_guard lock(mutex_);
    std::vector<drivers::ControllerCommand> commands(queue_.begin(), queue_.end());
    queue_.clear();
    return commands;
  }
  std::uint64_t dropped() {
    std::lock_guard lock(mutex_);
    return dropped_;
  }

 private:
  std::mutex mutex_;
  std::deque<drivers::ControllerCommand> queue_;
  std::uint64_t dropped_ = 0;
};

}  // namespace handgrid::daemon
