// The daemon's configuration: typed values, filled from the schema in config_schema.cpp.
#pragma once

#include "drivers/camera/v4l2/v4l2_camera.hpp"
#include "drivers/can/can_output_config.hpp"
#include "drivers/gpio/status_lights_config.hpp"
#include "drivers/modbus/modbus_server.hpp"
#include "formats/zones_file.hpp"

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace handgrid::daemon {

enum class CameraBackend { replay, v4l2 };

// The V4L2 cameras' defaults: the udev names the daemon's rules give the two USB cameras,
// uncompressed 640x480 at 30 fps, falling back to Motion-JPEG when the bus is full.
inline std::array<drivers::V4l2CameraConfig, 2> default_v4l2_cameras() {
  std::array<drivers::V4l2CameraConfig, 2> cameras;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    cameras[i].device = "/dev/handgrid-cam" + std::to_string(i);
    cameras[i].fallbacks = {{drivers::CaptureFormat::mjpeg, 640, 480, 30}};
  }
  return cameras;
}

// The lamps' lines by name, as the development host's and the test VM's gpio-sim chip names
// them (board/x86-dev-host.yaml).
inline drivers::StatusLightsConfig default_lights() {
  drivers::StatusLightsConfig lights;
  lights.green.line_name = "light-running";
  lights.amber.line_name = "light-degraded";
  lights.red.line_name = "light-fault";
  lights.blue.line_name = "light-degraded";
  return lights;
}

struct DaemonConfig {
  std::filesystem::path source;  // file the values came from; empty for the embedded default

  CameraBackend camera_backend = CameraBackend::replay;
  std::filesystem::path replay_recording;  // empty: the embedded simulated recording
  bool replay_loop = true;
  bool replay_recorded_speed = true;
  std::int64_t pairing_tolerance_us = 8333;
  // V4L2 back end: cam0 and cam1 in the calibration's camera order.
  std::array<drivers::V4l2CameraConfig, 2> v4l2_cameras = default_v4l2_cameras();
  std::filesystem::path v4l2_calibration;  // empty: calibration.yaml beside the config file

  cv::Vec3d grid_origin_m{0.3, -0.1, 0.0};
  cv::Vec3d grid_size_m{1.1, 0.5, 0.3};
  double grid_step_m = 0.05;
  double hand_cube_m = 0.05;

  int scale_level = 1;
  double skin_threshold = 0.4;
  double cell_prior = 0.05;
  std::filesystem::path skin_model;  // empty: the built-in skin model
  cv::Vec3d left_shoulder_m{0.66, -0.25, 0.35};
  cv::Vec3d right_shoulder_m{1.04, -0.25, 0.35};
  cv::Vec3d palm_offset_m{0.003, 0.012, 0.008};

  bool recognition_enabled = true;
  std::filesystem::path recognition_model;  // empty: the model installed in share/handgrid
  double recognition_max_latency_s = 0.3;
  // Table zones of this workbench in the world frame; the defaults are the simulated workbench's.
  std::vector<formats::Zone> zones{
      {"cube_vendor", {1.08, 0.12, 0.0}, {1.38, 0.40, 0.20}},
      {"bolt_box", {0.30, -0.04, 0.0}, {0.58, 0.20, 0.20}},
      {"tower", {0.72, 0.06, 0.0}, {0.98, 0.32, 0.35}},
  };

  double hand_positions_hz = 10.0;

  // outputs.modbus: the Modbus TCP server and RTU slave for the robot controller (docs/modbus.md).
  drivers::modbus::ServerOptions modbus;
  // outputs.can: frames of config/handgrid.dbc on SocketCAN (docs/can.md).
  drivers::CanOutputConfig can;
  // outputs.lights: the status lights on GPIO (docs/lights.md). The chip and polarity keys
  // apply to every lamp; status_lights_config() puts them into each lamp's line.
  bool lights_enabled = false;
  drivers::StatusLightsConfig lights = default_lights();
  std::string lights_chip = "handgrid-sim";
  bool lights_active_low = false;

  // console: the serial diagnostics console.
  std::string console_device;  // empty: none; "stdin": the daemon's own terminal
  int console_baud = 115200;
  std::string console_pin;  // empty: every command is allowed
};

struct ConfigProblem {
  int line = 0;  // 1-based; 0 when the problem is with the file as a whole
  int column = 0;
  std::string key;
  std::string problem;
};

// Thrown with every problem of one file, so the integrator fixes them all in one round.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::filesystem::path file, std::vector<ConfigProblem> problems);
  const std::vector<ConfigProblem>& problems() const { return problems_; }

 private:
  std::vector<ConfigProblem> problems_;
};

// `lights` with the chip and polarity every lamp shares.
drivers::StatusLightsConfig status_lights_config(const DaemonConfig& config);

// Reads and validates a YAML file; relative paths in it are relative to the file's folder.
DaemonConfig load_config(const std::filesystem::path& file);
// Validates YAML text as if read from `file_name` (for tests and `config check`).
DaemonConfig parse_config(const std::string& yaml_text, const std::filesystem::path& file_name);
// The reference page of every key: type, default, range and description, as Markdown.
std::string config_reference_markdown();

}  // namespace handgrid::daemon
