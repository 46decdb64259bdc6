// What the Modbus endpoints share: the latest published state, the controller's heartbeat,
// the command sink and the counters. Every lock is held for a copy of a few hundred bytes.
#pragma once

#include "drivers/modbus/heartbeat_monitor.hpp"
#include "drivers/modbus/modbus_server.hpp"

#include <atomic>
#include <mutex>
#include <vector>

namespace handgrid::drivers::modbus {

std::int64_t monotonic_now_us();

struct ServedView {
  ApplianceState state;  // with fault_heartbeat_lost raised by the heartbeat monitor
  std::uint16_t heartbeat_echo = 0;
};

class ServedState {
 public:
  ServedState(std::int64_t heartbeat_timeout_us, ControllerCommandSink& sink)
      : heartbeat_(heartbeat_timeout_us), sink_(sink) {}

  void publish(const ApplianceState& state);
  ServedView view(std::int64_t now_us) const;
  // Delivers the commands of one accepted write; heartbeats also feed the monitor.
  void deliver(const std::vector<ControllerCommand>& commands, std::int64_t now_us);
  bool heartbeat_lost(std::int64_t now_us) const;

  struct Counters {
    std::atomic<std::uint64_t> requests{0}, exceptions{0}, refused_writes{0};
    std::atomic<std::uint64_t> clients_accepted{0}, clients_rejected{0}, clients_idle_closed{0};
    std::atomic<std::uint64_t> malformed_frames{0};
    std::atomic<bool> rtu_port_failed{false};
  };
  Counters counters;

 private:
  mutable std::mutex mutex_;
  ApplianceState state_;
  HeartbeatMonitor heartbeat_;
  ControllerCommandSink& sink_;
};

}  // namespace handgrid::drivers::modbus
