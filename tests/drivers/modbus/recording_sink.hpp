// A command sink that keeps what it is given, for the tests to wait on.
#pragma once

#include "drivers/outputs/appliance_state.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <vector>

namespace handgrid::drivers::modbus::test {

class RecordingSink : public ControllerCommandSink {
 public:
  void submit(const ControllerCommand& command) override {
    std::lock_guard lock(mutex_);
    commands_.push_back(command);
    changed_.notify_all();
  }
  // The commands once there are at least `count`, or whatever came within a generous deadline.
  std::vector<ControllerCommand> wait_for(std::size_t count) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, std::chrono::seconds(20), [&] { return commands_.size() >= count; });
    return commands_;
  }
  std::vector<ControllerCommand> commands() {
    std::lock_guard lock(mutex_);
    return commands_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<ControllerCommand> commands_;
};

}  // namespace handgrid::drivers::modbus::test
