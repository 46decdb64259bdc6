// The serial console's `selftest` aiming check: how much of the volume of interest and of each
// table zone every camera sees with the calibration in use, whether both cameras deliver frames
// of the calibrated size, and, with the board laid back at its calibration place, whether a
// camera has moved since.
#pragma once

#include "daemon/config/daemon_config.hpp"
#include "daemon/console/calibrate_frame_tap.hpp"
#include "daemon/console/command_interpreter.hpp"

#include <chrono>
#include <filesystem>
#include <memory>

namespace handgrid::daemon {

struct SelftestCommandSetup {
  std::shared_ptr<FrameTap> frames;  // the daemon's cameras; null: the frame checks are skipped
  std::filesystem::path calibration_file;
  std::chrono::milliseconds frame_wait{3000};
};

// config: the volume (grid.origin_m, grid.size_m) and zones; must outlive the command.
void add_selftest_command(CommandInterpreter& interpreter, const DaemonConfig& config,
                          SelftestCommandSetup setup);

}  // namespace handgrid::daemon
