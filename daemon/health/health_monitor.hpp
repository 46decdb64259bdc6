// The appliance's health state machine: from what the cameras, the tracking loop, the outputs
// and the controller link report, one state (booting, running, degraded, fault), the fault bits
// and a reason a field engineer can read. It drives the lights, the Modbus and CAN status and
// the console. Pure: the daemon samples the inputs and calls evaluate() at its own rate.
#pragma once

#include "drivers/outputs/appliance_state.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace handgrid::daemon {

// One camera as the reason names it: "cam1 (/dev/handgrid-cam1)".
struct CameraCondition {
  std::string label;
  bool delivering = true;
};

struct HealthInputs {
  std::int64_t now_us = 0;  // monotonic
  int cameras_configured = 2;
  int cameras_streaming = 0;  // delivering frames now
  int cameras_lost = 0;       // vanished or stalled, being reopened
  // Each camera, in calibration order, when known: a camera not delivering is then named in the
  // reason with the cameras tracking on without it; otherwise only counted.
  std::vector<CameraCondition> cameras;
  bool cameras_dropping = false;  // frames dropped or left unpaired since the last evaluation
  // Capture time of the last tracked frame pair on the monotonic clock; 0 before the first.
  std::int64_t last_pair_us = 0;
  bool tracking_enabled = true;
  bool recognition_ok = true;           // enabled with a model loaded, or deliberately disabled
  std::uint16_t output_fault_bits = 0;  // fault_output when an output reports a failure
  bool heartbeat_required = false;      // the controller is expected to write its heartbeat
  std::int64_t last_heartbeat_us = 0;   // 0: none yet
  bool config_rejected = false;         // the last reload was refused; running on the previous file
  bool stopping = false;
};

struct HealthTimeouts {
  std::int64_t stall_us = 2'000'000;        // no frame pair for this long: tracking stalled
  std::int64_t heartbeat_us = 1'000'000;    // no controller heartbeat for this long: link lost
  std::int64_t boot_grace_us = 10'000'000;  // cameras may take this long to deliver at start
};

struct HealthReport {
  drivers::Health health = drivers::Health::booting;
  std::uint16_t fault_bits = 0;
  std::string reason;  // empty when running without a remark
};

class HealthMonitor {
 public:
  HealthMonitor(HealthTimeouts timeouts, std::int64_t start_us);

  // The state for the inputs; remembers whether tracking has ever run, so a daemon that has
  // never delivered stays `booting` (not `fault`) through its boot grace period.
  HealthReport evaluate(const HealthInputs& in);

  // How many times the state changed, for the console and the log.
  std::uint64_t transitions() const { return transitions_; }
  // A reload may change the timeouts; the next evaluation uses them.
  void set_timeouts(const HealthTimeouts& timeouts) { timeouts_ = timeouts; }

 private:
  HealthTimeouts timeouts_;
  std::int64_t start_us_;
  bool ever_tracked_ = false;
  drivers::Health last_ = drivers::Health::booting;
  std::uint64_t transitions_ = 0;
};

std::string_view health_name(drivers::Health health);

}  // namespace handgrid::daemon
