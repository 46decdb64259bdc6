// The published copy and the heartbeat, shared by the TCP and RTU threads.
#include "drivers/modbus/served_state.hpp"

#include <chrono>

namespace handgrid::drivers::modbus {

std::int64_t monotonic_now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void ServedState::publish(const ApplianceState& state) {
  std::lock_guard lock(mutex_);
  state_ = state;
}

ServedView ServedState::view(std::int64_t now_us) const {
  std::lock_guard lock(mutex_);
  ServedView view{state_, heartbeat_.last_value()};
  if (heartbeat_.lost(now_us)) {
    view.state.fault_bits |= fault_heartbeat_lost;
    // The robot must not rely on hands reported over a dead link.
    if (view.state.health != Health::stopping) view.state.health = Health::fault;
  }
  return view;
}

void ServedState::deliver(const std::vector<ControllerCommand>& commands, std::int64_t now_us) {
  {
    std::lock_guard lock(mutex_);
    for (const auto& command : commands) {
      if (command.kind == ControllerCommand::Kind::heartbeat) {
        heartbeat_.beat(now_us, static_cast<std::uint16_t>(command.value));
      }
    }
  }
  for (const auto& command : commands) sink_.submit(command);
}

bool ServedState::heartbeat_lost(std::int64_t now_us) const {
  std::lock_guard lock(mutex_);
  return heartbeat_.lost(now_us);
}

}  // namespace handgrid::drivers::modbus
