// The controller's heartbeat: it writes a holding register at least every timeout, and when
// the writes stop the appliance raises fault_heartbeat_lost. Monitoring starts with the first
// write, so a cell whose controller never uses the heartbeat is not put in fault. Pure: the
// caller passes the monotonic time.
#pragma once

#include <cstdint>

namespace handgrid::drivers::modbus {

class HeartbeatMonitor {
 public:
  // timeout_us 0 turns monitoring off (never lost).
  explicit HeartbeatMonitor(std::int64_t timeout_us) : timeout_us_(timeout_us) {}

  void beat(std::int64_t now_us, std::uint16_t value) {
    last_beat_us_ = now_us;
    last_value_ = value;
    armed_ = true;
  }
  bool lost(std::int64_t now_us) const {
    return timeout_us_ > 0 && armed_ && now_us - last_beat_us_ > timeout_us_;
  }
  bool armed() const { return armed_; }
  std::uint16_t last_value() const { return last_value_; }

 private:
  std::int64_t timeout_us_;
  std::int64_t last_beat_us_ = 0;
  std::uint16_t last_value_ = 0;
  bool armed_ = false;
};

}  // namespace handgrid::drivers::modbus
