// The serial console's `calibrate` command for the field: it walks the integrator through the
// lens of each camera (live capture with progress), the cameras' poses from the board on the
// desk, and saving calibration.yaml atomically (a temporary file renamed over it, the previous
// one kept as .bak), which needs `unlock PIN`.
#pragma once

#include "algorithms/geometry/camera_model.hpp"
#include "daemon/config/daemon_config.hpp"
#include "daemon/console/calibrate_capture.hpp"
#include "daemon/console/calibrate_frame_tap.hpp"
#include "daemon/console/command_interpreter.hpp"

#include <filesystem>
#include <memory>

namespace handgrid::daemon {

struct CalibrateCommandSetup {
  std::shared_ptr<FrameTap> frames;            // the daemon's cameras
  std::filesystem::path calibration_file;      // what `calibrate save` replaces
  LiveCaptureOptions capture;                  // views and deadline of `calibrate intrinsics`
  std::chrono::milliseconds frame_wait{3000};  // for one frame of each camera (extrinsics)
};

// The calibration the daemon's V4L2 cameras use: cameras.v4l2.calibration, else
// calibration.yaml beside the configuration file (or in the configuration folder).
std::filesystem::path calibration_file_of(const DaemonConfig& config);

// Writes rig to file.part, copies an existing file to file.bak, and renames file.part over file,
// so that at every instant file is either the old or the new calibration, complete.
void save_calibration_keeping_backup(const std::filesystem::path& file, const RigCalibration& rig);

// `interpreter` must outlive the command: `calibrate save` asks it whether it is unlocked.
void add_calibrate_command(CommandInterpreter& interpreter, CalibrateCommandSetup setup);

}  // namespace handgrid::daemon
