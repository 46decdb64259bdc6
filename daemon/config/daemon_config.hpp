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
#include <map>
#include <optional>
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
  // Every key the board file or the configuration file set, with its value as YAML text (the
  // board's first, the file's over them): what `config get` shows and what a reload compares.
  std::map<std::string, std::string> values;

  std::string board;  // empty: none; else a board/<name>.yaml whose values are the defaults

  CameraBackend camera_backend = CameraBackend::replay;
  std::filesystem::path replay_recording;  // empty: the embedded simulated recording
  bool replay_loop = true;
  bool replay_recorded_speed = true;
  std::uint64_t replay_hold_after_frames = 0;   // diagnostic: stop delivering after this many
  int replay_hold_camera = -1;                  // the camera that holds; -1: all of them
  std::int64_t replay_hold_for_us = 0;          // then deliver again; 0: hold for good
  std::int64_t camera_lost_after_us = 250'000;  // no frame for this long: the camera is lost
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
  cv::Vec3d palm_offset_m{0.003, 0.007, 0.008};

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
  std::string log_level = "info";

  // health: the state machine's timeouts (daemon/health).
  std::int64_t health_stall_timeout_us = 1'000'000;
  std::int64_t health_boot_grace_us = 10'000'000;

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

  // recording: field recordings of both cameras, started from the console (`record start`).
  std::filesystem::path recording_directory;  // empty: recording is not possible
  std::uint64_t recording_max_bytes = 4ull << 30;
  std::uint64_t recording_min_free_bytes = 1ull << 30;
  bool recording_png = false;  // lossless PNG instead of JPEG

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

// How a key takes a new value on SIGHUP or `config set`.
enum class KeyChange {
  live,     // applied at once
  restart,  // kept until the daemon restarts
};

// The keys whose values differ between two configurations, each with how it changes.
std::vector<std::pair<std::string, KeyChange>> changed_keys(const DaemonConfig& before,
                                                            const DaemonConfig& after);
// The value of `key`: as the files set it, else its default; nullopt for an unknown key.
std::optional<std::string> config_value(const DaemonConfig& config, const std::string& key);
// Every key of the schema, in the reference's order.
std::vector<std::string> config_keys();
// `yaml_text` with `key` set to `value_text` (a YAML value), for `config set`; the result is
// not validated. Throws std::invalid_argument for an unknown key or a value that is no YAML.
std::string yaml_with_value(const std::string& yaml_text, const std::string& key,
                            const std::string& value_text);

// `lights` with the chip and polarity every lamp shares.
drivers::StatusLightsConfig status_lights_config(const DaemonConfig& config);

// Reads and validates a YAML file; relative paths in it are relative to the file's folder.
// A `board: NAME` key reads <board_dir>/NAME.yaml first; the file's own keys override it.
DaemonConfig load_config(const std::filesystem::path& file);
// The embedded default's YAML: the development setup, the simulated replay and Modbus TCP on
// this machine only, on an unprivileged port (docs/modbus.md). parse_config of it, with an empty
// file name, is the configuration without --config and without an installed file.
const std::string& embedded_default_yaml();
// Where board files are looked up: share/handgrid/board.
std::filesystem::path board_dir();
// Validates YAML text as if read from `file_name` (for tests and `config check`).
DaemonConfig parse_config(const std::string& yaml_text, const std::filesystem::path& file_name);
// The reference page of every key: type, default, range and description, as Markdown.
std::string config_reference_markdown();

}  // namespace handgrid::daemon
