// `cams`: each camera as a field engineer needs it — device, state, the mode it streams or why it
// was lost, frames, drops, reopen attempts and the rate measured since the last `cams`.
#pragma once

#include "daemon/console/command_interpreter.hpp"
#include "drivers/camera/camera.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace handgrid::daemon {

struct CameraReport {
  std::string name;  // the device path, or the recording's camera for a replay
  drivers::CameraHealth health;
};

struct PairingCounters {
  std::uint64_t capture_dropped = 0;   // frames the capture queues dropped
  std::uint64_t unpaired_dropped = 0;  // frames without a partner within the tolerance
};

// `now` is the clock the rates are measured with (steady_clock in the daemon).
ConsoleCommand cams_command(std::function<std::vector<CameraReport>()> cameras,
                            std::function<PairingCounters()> counters,
                            std::function<std::chrono::steady_clock::time_point()> now);

}  // namespace handgrid::daemon
