// Every configuration key is declared here once, with its type, default, range and description;
// validation and the reference page are generated from this table.
#include "daemon/config/daemon_config.hpp"

#include "base/install_paths.hpp"
#include "drivers/modbus/client_allowlist.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <deque>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace handgrid::daemon {
namespace {

// A lamp's line in the configuration is its offset (all digits) or its line name.
void set_lamp_line(drivers::LineSpec& line, const std::string& text) {
  const bool is_offset = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  line.offset = is_offset ? std::optional<unsigned>(std::stoul(text)) : std::nullopt;
  line.line_name = is_offset ? std::string() : text;
}

enum class KeyType { boolean, integer, number, text, path, vec3, choice, zones, address_list };

struct KeySpec {
  const char* key;
  KeyType type;
  const char* default_text;
  double min = 0;
  double max = 0;
  std::vector<std::string> choices;
  const char* help;
  // Stores a validated value; only called after the node passed the type and range checks.
  std::function<void(DaemonConfig&, const YAML::Node&, const std::filesystem::path& base)> store;
  KeyChange change = KeyChange::restart;
};

// The keys a reload or `config set` applies at once; each is read where it is used on every
// use (the main loop, the log, the console, the outputs runner). Everything else is opened or
// built once at start (cameras, tracker, recogniser, output ports, GPIO lines) and needs a
// restart.
const std::set<std::string>& live_keys() {
  static const std::set<std::string> keys = {"log.level", "log.hand_positions_hz", "console.pin",
                                             "health.stall_timeout_ms", "health.boot_grace_s"};
  return keys;
}

// One key of the V4L2 camera `index` (cameras.v4l2.cam0.device, ...).
KeySpec v4l2_key(int index, const char* leaf, KeyType type, const char* default_text, double min,
                 double max, std::vector<std::string> choices, const char* help,
                 std::function<void(drivers::V4l2CameraConfig&, const YAML::Node&)> store) {
  // KeySpec holds a const char*: the names live as long as the schema, and a deque never moves
  // its strings.
  static std::deque<std::string> names;
  names.push_back("cameras.v4l2.cam" + std::to_string(index) + "." + leaf);
  return {names.back().c_str(),
          type,
          default_text,
          min,
          max,
          std::move(choices),
          help,
          [index, store](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
            store(c.v4l2_cameras[index], n);
          }};
}

std::vector<KeySpec> v4l2_camera_keys(int index) {
  const bool first = index == 0;
  return {
      v4l2_key(index, "device", KeyType::text, first ? "/dev/handgrid-cam0" : "/dev/handgrid-cam1",
               0, 0, {},
               "Device node of this camera: a stable name (/dev/v4l/by-id/..., "
               "/dev/v4l/by-path/... or the udev name), looked up again at every reopen.",
               [](drivers::V4l2CameraConfig& c, const YAML::Node& n) {
                 c.device = n.as<std::string>();
               }),
      v4l2_key(index, "format", KeyType::choice, "yuyv", 0, 0, {"yuyv", "mjpeg"},
               "Pixel format to stream: uncompressed `yuyv`, or `mjpeg` (decoded with "
               "libjpeg-turbo), which needs a fifth of the USB bandwidth.",
               [](drivers::V4l2CameraConfig& c, const YAML::Node& n) {
                 c.mode.format = n.as<std::string>() == "mjpeg" ? drivers::CaptureFormat::mjpeg
                                                                : drivers::CaptureFormat::yuyv;
               }),
      v4l2_key(
          index, "width", KeyType::integer, "640", 16, 8192, {},
          "Image width in pixels; must be the calibration's.",
          [](drivers::V4l2CameraConfig& c, const YAML::Node& n) { c.mode.width = n.as<int>(); }),
      v4l2_key(
          index, "height", KeyType::integer, "480", 16, 8192, {},
          "Image height in pixels; must be the calibration's.",
          [](drivers::V4l2CameraConfig& c, const YAML::Node& n) { c.mode.height = n.as<int>(); }),
      v4l2_key(
          index, "fps", KeyType::number, "30", 1, 1000, {}, "Frames per second to ask for.",
          [](drivers::V4l2CameraConfig& c, const YAML::Node& n) { c.mode.fps = n.as<double>(); }),
      v4l2_key(index, "fallback", KeyType::text, "mjpeg 640x480@30", 0, 0, {},
               "Modes to try in order when the one above cannot stream (a full USB bus) or is "
               "not offered: comma-separated `FORMAT WIDTHxHEIGHT@FPS`; empty for none. A "
               "different size needs a calibration of that size.",
               [](drivers::V4l2CameraConfig& c, const YAML::Node& n) {
                 const auto modes = drivers::parse_capture_modes(n.as<std::string>());
                 if (!modes) {
                   throw std::invalid_argument(
                       "'" + n.as<std::string>() +
                       "' is not a list of modes (expected e.g. mjpeg 640x480@30, yuyv "
                       "320x240@15)");
                 }
                 c.fallbacks = *modes;
               }),
      v4l2_key(index, "lock_controls", KeyType::boolean, "true", 0, 0, {},
               "After the settle time, turn automatic white balance, exposure and gain off at "
               "the values they reached (logged): skin colours must not drift.",
               [](drivers::V4l2CameraConfig& c, const YAML::Node& n) {
                 c.lock_controls = n.as<bool>();
               }),
      v4l2_key(index, "settle_ms", KeyType::integer, "3000", 0, 60000, {},
               "Time from the start of streaming to locking the controls, milliseconds.",
               [](drivers::V4l2CameraConfig& c, const YAML::Node& n) {
                 c.settle = std::chrono::milliseconds(n.as<int>());
               }),
      v4l2_key(index, "stall_timeout_ms", KeyType::integer, "2000", 100, 60000, {},
               "No frame for this long marks the camera lost; the capture thread then reopens "
               "it with back-off.",
               [](drivers::V4l2CameraConfig& c, const YAML::Node& n) {
                 c.stall_timeout = std::chrono::milliseconds(n.as<int>());
               }),
  };
}

// The schema's table with each V4L2 camera's keys inserted after cameras.v4l2.calibration.
std::vector<KeySpec> with_v4l2_camera_keys(const std::vector<KeySpec>& keys) {
  std::vector<KeySpec> out;
  for (const auto& key : keys) {
    const bool anchor = std::string(key.key) == "cameras.v4l2.calibration";
    out.push_back(key);
    if (!anchor) continue;
    for (int camera = 0; camera < 2; ++camera) {
      for (auto& camera_key : v4l2_camera_keys(camera)) out.push_back(std::move(camera_key));
    }
  }
  return out;
}

const std::vector<KeySpec>& declared_keys();

const std::vector<KeySpec>& schema() {
  static const std::vector<KeySpec> keys = [] {
    std::vector<KeySpec> all = with_v4l2_camera_keys(declared_keys());
    for (auto& key : all) {
      if (live_keys().count(key.key) != 0) key.change = KeyChange::live;
    }
    return all;
  }();
  return keys;
}

const KeySpec* find_key(const std::string& key) {
  for (const auto& s : schema()) {
    if (key == s.key) return &s;
  }
  return nullptr;
}

const std::vector<KeySpec>& declared_keys() {
  static const std::vector<KeySpec> keys = {
      {"board",
       KeyType::text,
       "",
       0,
       0,
       {},
       "Board this appliance runs on (raspberry-pi-4, raspberry-pi-5, generic-aarch64, "
       "x86-dev-host): its file in share/handgrid/board gives the defaults of the lights' chip "
       "and lines, the console UART and baud, the CAN interface and the RS-485 port; any key "
       "set in this file overrides the board's value (docs/config.md, Boards). Empty: none.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.board = n.as<std::string>();
       }},
      {"cameras.backend",
       KeyType::choice,
       "replay",
       0,
       0,
       {"replay", "v4l2"},
       "Camera back end. `replay` plays a recording (handgrid-recording/1) as if it were live; "
       "`v4l2` captures the two USB cameras (docs/cameras.md).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.camera_backend =
             n.as<std::string>() == "v4l2" ? CameraBackend::v4l2 : CameraBackend::replay;
       }},
      {"cameras.replay.recording",
       KeyType::path,
       "(embedded simulated recording)",
       0,
       0,
       {},
       "Recording directory to replay, relative to this file. Empty: the simulated recording "
       "installed in share/handgrid/recordings/sim-default.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path& base) {
         const auto text = n.as<std::string>();
         c.replay_recording = text.empty() ? std::filesystem::path() : base / text;
       }},
      {"cameras.replay.loop",
       KeyType::boolean,
       "true",
       0,
       0,
       {},
       "Start again at the first frame after the last one.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.replay_loop = n.as<bool>();
       }},
      {"cameras.replay.speed",
       KeyType::choice,
       "recorded",
       0,
       0,
       {"recorded", "max"},
       "`recorded` paces frames at their capture times; `max` delivers them as fast as the "
       "pipeline takes them (for benchmarks and tests).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.replay_recorded_speed = n.as<std::string>() == "recorded";
       }},
      {"cameras.replay.hold_after_frames",
       KeyType::integer,
       "0",
       0,
       1e9,
       {},
       "Diagnostic: after this many frames per camera the replay stops delivering and holds, "
       "as a hung camera driver would, so the stall fault, the lights and the systemd watchdog "
       "can be checked on site. 0: never.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.replay_hold_after_frames = n.as<std::uint64_t>();
       }},
      {"cameras.replay.hold_camera",
       KeyType::choice,
       "all",
       0,
       0,
       {"all", "cam0", "cam1"},
       "Diagnostic: which camera hold_after_frames holds. One camera holding checks the "
       "one-camera tracking, the degraded state and its lights on site.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         const std::string camera = n.as<std::string>();
         c.replay_hold_camera = camera == "all" ? -1 : camera == "cam0" ? 0 : 1;
       }},
      {"cameras.replay.hold_for_ms",
       KeyType::integer,
       "0",
       0,
       3.6e6,
       {},
       "Diagnostic: how long a held camera holds before it delivers again, as a replugged "
       "camera would (the frames of the hold are skipped). 0: it holds for good.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.replay_hold_for_us = n.as<std::int64_t>() * 1000;
       }},
      {"cameras.lost_after_ms",
       KeyType::integer,
       "250",
       20,
       10000,
       {},
       "A camera that delivers no frame for this long counts as lost (as does one whose device "
       "fails or vanishes): tracking goes on with the other camera alone, flagged one-camera, "
       "and the health is degraded until the lost camera's frames pair again. Keep it below "
       "health.stall_timeout_ms.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.camera_lost_after_us = n.as<std::int64_t>() * 1000;
       }},
      {"cameras.pairing_tolerance_us",
       KeyType::integer,
       "8333",
       100,
       1e6,
       {},
       "Two frames form a pair when their capture times differ by at most this (half a frame "
       "period at 60 fps by default).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.pairing_tolerance_us = n.as<std::int64_t>();
       }},
      {"cameras.v4l2.calibration",
       KeyType::path,
       "(calibration.yaml beside this file)",
       0,
       0,
       {},
       "Calibration of the two V4L2 cameras (calibration.yaml of formats.md), relative to this "
       "file; its image size must be the cameras' width and height.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path& base) {
         const auto text = n.as<std::string>();
         c.v4l2_calibration = text.empty() ? std::filesystem::path() : base / text;
       }},
      {"grid.origin_m",
       KeyType::vec3,
       "[0.3, -0.1, 0.0]",
       -10,
       10,
       {},
       "Lower corner of the volume of interest in the world frame (formats.md), metres.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.grid_origin_m = {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()};
       }},
      {"grid.size_m",
       KeyType::vec3,
       "[1.1, 0.5, 0.3]",
       0.05,
       10,
       {},
       "Extent of the volume of interest along x, y, z, metres.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.grid_size_m = {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()};
       }},
      {"grid.step_m",
       KeyType::number,
       "0.05",
       0.005,
       0.5,
       {},
       "Cell size of the occupancy grid, metres (the paper's 0.05 gives 1694 cells).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.grid_step_m = n.as<double>();
       }},
      {"grid.hand_cube_m",
       KeyType::number,
       "0.05",
       0.01,
       0.3,
       {},
       "Side of the cube that stands for a hand when cells are projected into the cameras.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.hand_cube_m = n.as<double>();
       }},
      {"tracker.scale_level",
       KeyType::integer,
       "1",
       0,
       3,
       {},
       "Scale-space level the tracker works at: images are halved this many times.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.scale_level = n.as<int>();
       }},
      {"tracker.skin_threshold",
       KeyType::number,
       "0.4",
       0,
       1,
       {},
       "Skin probability above which a pixel counts as skin.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.skin_threshold = n.as<double>();
       }},
      {"tracker.cell_prior",
       KeyType::number,
       "0.05",
       0,
       1,
       {},
       "Global prior: cells whose likelihood is below it are not hand candidates.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.cell_prior = n.as<double>();
       }},
      {"tracker.skin_model",
       KeyType::path,
       "(built-in model)",
       0,
       0,
       {},
       "Skin model file learned by handgrid calibrate-skin (docs/skin-model.md), relative to "
       "this file. Empty: the built-in model of light to dark skin under indoor light.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path& base) {
         const auto text = n.as<std::string>();
         c.skin_model = text.empty() ? std::filesystem::path() : base / text;
       }},
      {"tracker.left_shoulder_m",
       KeyType::vec3,
       "[0.66, -0.25, 0.35]",
       -10,
       10,
       {},
       "Where the worker's left arm starts, world frame, metres: the hand is taken at the end of "
       "the arm's skin farthest from it. The default is a worker seated at the desk's front "
       "edge, centred on x = 0.85 m.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.left_shoulder_m = {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()};
       }},
      {"tracker.right_shoulder_m",
       KeyType::vec3,
       "[1.04, -0.25, 0.35]",
       -10,
       10,
       {},
       "Where the worker's right arm starts, world frame, metres (see tracker.left_shoulder_m).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.right_shoulder_m = {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()};
       }},
      {"tracker.palm_offset_m",
       KeyType::vec3,
       "[0.003, 0.007, 0.008]",
       -0.1,
       0.1,
       {},
       "Added to every reported hand position, world frame, metres: from where the hand cube "
       "fits the skin (pulled back along the wrist) to the palm centre (docs/accuracy.md).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.palm_offset_m = {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()};
       }},
      {"recognition.enabled",
       KeyType::boolean,
       "true",
       0,
       0,
       {},
       "Recognise the assembly steps of both hands from the tracked positions.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.recognition_enabled = n.as<bool>();
       }},
      {"recognition.model",
       KeyType::path,
       "(installed model)",
       0,
       0,
       {},
       "Recogniser model file (handgrid train), relative to this file. Empty: "
       "share/handgrid/tower-task.model.yaml, trained on the simulated workbench.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path& base) {
         const auto text = n.as<std::string>();
         c.recognition_model = text.empty() ? std::filesystem::path() : base / text;
       }},
      {"recognition.max_latency_s",
       KeyType::number,
       "0.3",
       0.05,
       2.0,
       {},
       "Longest delay from a frame to its decided actions (features and decoder lag).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.recognition_max_latency_s = n.as<double>();
       }},
      {"zones",
       KeyType::zones,
       "(the simulated workbench's)",
       0,
       0,
       {},
       "Table zones in the world frame, a list of {name, min: [x, y, z], max: [x, y, z]} with "
       "the names the model was trained with (cube_vendor, bolt_box, tower).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.zones.clear();
         for (const auto& z : n) {
           c.zones.push_back(
               {z["name"].as<std::string>(),
                {z["min"][0].as<double>(), z["min"][1].as<double>(), z["min"][2].as<double>()},
                {z["max"][0].as<double>(), z["max"][1].as<double>(), z["max"][2].as<double>()}});
         }
       }},
      {"log.hand_positions_hz",
       KeyType::number,
       "10",
       0,
       100,
       {},
       "Rate of the live hand-position lines on standard output; 0 turns them off.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.hand_positions_hz = n.as<double>();
       }},
      {"log.level",
       KeyType::choice,
       "info",
       0,
       0,
       {"error", "warning", "info", "debug"},
       "Least severe log messages written: `error`, `warning`, `info` (state changes, outputs "
       "opened, reloads) or `debug`. The console's `log level` changes it until the next reload.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.log_level = n.as<std::string>();
       }},
      {"health.stall_timeout_ms",
       KeyType::integer,
       "1000",
       100,
       60000,
       {},
       "No frame pair tracked for this long is a fault (tracking stalled): red light, "
       "fault_tracking_stalled.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.health_stall_timeout_us = n.as<std::int64_t>() * 1000;
       }},
      {"health.boot_grace_s",
       KeyType::number,
       "10",
       0,
       600,
       {},
       "Time after start the cameras have to deliver a first pair before its absence is a "
       "fault; until then the state is booting.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.health_boot_grace_us = static_cast<std::int64_t>(n.as<double>() * 1e6);
       }},
      // outputs.modbus: one block, kept together (docs/modbus.md explains each key).
      {"outputs.modbus.tcp.enabled",
       KeyType::boolean,
       "false",
       0,
       0,
       {},
       "Serve the robot controller over Modbus TCP (docs/modbus.md has the register map).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.modbus.tcp.enabled = n.as<bool>();
       }},
      {"outputs.modbus.tcp.address",
       KeyType::text,
       "0.0.0.0",
       0,
       0,
       {},
       "IPv4 address to listen on: 0.0.0.0 for every interface, 127.0.0.1 for this machine "
       "only, or the address of the robot cell's network interface.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.modbus.tcp.address = n.as<std::string>();
       }},
      {"outputs.modbus.tcp.port",
       KeyType::integer,
       "502",
       1,
       65535,
       {},
       "TCP port. 502 is the Modbus standard (below 1024: the service needs "
       "CAP_NET_BIND_SERVICE); the development configuration uses 1502.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.modbus.tcp.port = static_cast<std::uint16_t>(n.as<int>());
       }},
      {"outputs.modbus.tcp.idle_timeout_s",
       KeyType::number,
       "60",
       0.1,
       3600,
       {},
       "A client that sends nothing, or stops in the middle of a request, for this long is "
       "disconnected, freeing its place for others.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.modbus.tcp.idle_timeout_us = static_cast<std::int64_t>(n.as<double>() * 1e6);
       }},
      {"outputs.modbus.tcp.max_clients",
       KeyType::integer,
       "8",
       1,
       64,
       {},
       "Clients served at once; a connection over the limit is closed at once.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.modbus.tcp.max_clients = n.as<int>();
       }},
      {"outputs.modbus.tcp.write_allowlist",
       KeyType::address_list,
       "[]",
       0,
       0,
       {},
       "Clients that may write the holding registers (commands, heartbeat), e.g. "
       "[192.168.10.5, 10.0.0.0/24]. Writes from anyone else get exception 01; reads are "
       "always served. Empty: nobody may write.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.modbus.tcp.write_allowlist.clear();
         for (const auto& entry : n) c.modbus.tcp.write_allowlist.push_back(entry.Scalar());
       }},
      {"outputs.modbus.rtu.enabled",
       KeyType::boolean,
       "false",
       0,
       0,
       {},
       "Serve the same register map as a Modbus RTU slave on a serial port (RS-485).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.modbus.rtu.enabled = n.as<bool>();
       }},
      {"outputs.modbus.rtu.device",
       KeyType::text,
       "/dev/ttyS1",
       0,
       0,
       {},
       "Serial port of the RS-485 transceiver (the board file names the UART), e.g. "
       "/dev/ttyS1 or /dev/ttyUSB0.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.modbus.rtu.device = n.as<std::string>();
       }},
      {"outputs.modbus.rtu.baud",
       KeyType::integer,
       "19200",
       1200,
       921600,
       {},
       "Line speed in bit/s; must match the controller.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.modbus.rtu.baud = n.as<int>();
       }},
      {"outputs.modbus.rtu.parity",
       KeyType::choice,
       "even",
       0,
       0,
       {"none", "even", "odd"},
       "Parity; even is the Modbus default. With none, the standard asks for 2 stop bits.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         const auto text = n.as<std::string>();
         c.modbus.rtu.parity = text == "none"  ? drivers::modbus::Parity::none
                               : text == "odd" ? drivers::modbus::Parity::odd
                                               : drivers::modbus::Parity::even;
       }},
      {"outputs.modbus.rtu.stop_bits",
       KeyType::integer,
       "1",
       1,
       2,
       {},
       "Stop bits, 1 or 2.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.modbus.rtu.stop_bits = n.as<int>();
       }},
      {"outputs.modbus.rtu.slave_id",
       KeyType::integer,
       "1",
       1,
       247,
       {},
       "This appliance's address on the RS-485 line; requests for other addresses are ignored.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.modbus.rtu.slave_id = n.as<int>();
       }},
      {"outputs.modbus.rtu.rs485",
       KeyType::boolean,
       "false",
       0,
       0,
       {},
       "Ask the UART driver to switch the transceiver's direction with RTS (kernel RS-485 "
       "mode). Leave false for transceivers that switch by themselves; the daemon reports a "
       "UART whose driver cannot.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.modbus.rtu.rs485 = n.as<bool>();
       }},
      {"outputs.modbus.rtu.allow_writes",
       KeyType::boolean,
       "true",
       0,
       0,
       {},
       "Accept commands and the heartbeat from the RTU master (the line is wired to the "
       "controller alone); false answers writes with exception 01.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.modbus.rtu.allow_writes = n.as<bool>();
       }},
      {"outputs.modbus.heartbeat_timeout_s",
       KeyType::number,
       "2",
       0,
       60,
       {},
       "Once the controller has written the heartbeat register, it must write it again within "
       "this time or fault_heartbeat_lost is raised; 0 turns the check off.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.modbus.heartbeat_timeout_us = static_cast<std::int64_t>(n.as<double>() * 1e6);
       }},
      {"outputs.can.enabled",
       KeyType::boolean,
       "false",
       0,
       0,
       {},
       "Send hand positions, actions and status on CAN and take the controller's commands "
       "(frames and signals: config/handgrid.dbc, docs/can.md).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.can.enabled = n.as<bool>();
       }},
      {"outputs.can.interface",
       KeyType::text,
       "can0",
       0,
       0,
       {},
       "SocketCAN interface. handgridd opens it when it appears and again after it goes down; "
       "set it up with restart-ms for bus-off recovery (docs/can.md).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.can.interface = n.as<std::string>();
       }},
      {"outputs.can.id_base",
       KeyType::integer,
       "256",
       0,
       2028,
       {},
       "Identifier of HG_Status; every other frame is this plus its offset in "
       "config/handgrid.dbc, which is written for 256 (0x100).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.can.id_base = n.as<std::uint32_t>();
       }},
      {"outputs.can.fd",
       KeyType::boolean,
       "false",
       0,
       0,
       {},
       "Send CAN FD frames (same identifiers and payloads); the interface must be in FD mode.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.can.fd = n.as<bool>();
       }},
      {"console.device",
       KeyType::text,
       "",
       0,
       0,
       {},
       "Serial port of the diagnostics console (e.g. /dev/ttyAMA0, /dev/ttyS0, /dev/ttyGS0), "
       "`stdin` for the daemon's own terminal, empty for none. 8N1, no flow control.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.console_device = n.as<std::string>();
       }},
      {"console.baud",
       KeyType::integer,
       "115200",
       9600,
       921600,
       {},
       "Console baud rate: 9600, 19200, 38400, 57600, 115200, 230400, 460800 or 921600.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.console_baud = n.as<int>();
       }},
      {"console.pin",
       KeyType::text,
       "",
       0,
       0,
       {},
       "PIN that `unlock` asks for before commands that change anything; empty allows them "
       "all (development only).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.console_pin = n.as<std::string>();
       }},
      {"recording.directory",
       KeyType::path,
       "",
       0,
       0,
       {},
       "Folder for field recordings (`record start` on the console), relative to this file; "
       "each recording is a new handgrid-recording/1 folder rec-<UTC time> in it. Empty: "
       "recording is off. The service may write only below /var/lib/handgrid.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path& base) {
         const auto text = n.as<std::string>();
         c.recording_directory = text.empty() ? std::filesystem::path() : base / text;
       }},
      {"recording.max_bytes",
       KeyType::integer,
       "4294967296",
       1e6,
       1e15,
       {},
       "A recording stops before its images would exceed this many bytes (4 GiB: about 6 "
       "minutes of two 640x480 JPEG streams at 30 fps).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.recording_max_bytes = n.as<std::uint64_t>();
       }},
      {"recording.min_free_bytes",
       KeyType::integer,
       "1073741824",
       0,
       1e15,
       {},
       "Free space a recording always leaves on its filesystem (statvfs, checked before every "
       "frame pair): recording never fills the disk.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.recording_min_free_bytes = n.as<std::uint64_t>();
       }},
      {"recording.encoding",
       KeyType::choice,
       "jpeg",
       0,
       0,
       {"jpeg", "png"},
       "Image files of a recording: `jpeg` (quality 92, about a tenth of the size) or lossless "
       "`png`.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.recording_png = n.as<std::string>() == "png";
       }},
      {"outputs.lights.enabled",
       KeyType::boolean,
       "false",
       0,
       0,
       {},
       "Drive the status lights on GPIO lines (docs/lights.md). Off in the embedded replay, "
       "which has no GPIO.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.lights_enabled = n.as<bool>();
       }},
      {"outputs.lights.kind",
       KeyType::choice,
       "stack",
       0,
       0,
       {"stack", "rgb"},
       "`stack`: a green/amber/red stack light; `rgb`: one RGB light (red, green, blue channels).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.lights.kind =
             n.as<std::string>() == "rgb" ? drivers::LightKind::rgb : drivers::LightKind::stack;
       }},
      {"outputs.lights.chip",
       KeyType::text,
       "handgrid-sim",
       0,
       0,
       {},
       "GPIO chip of every lamp: path, name, label or number (`gpiodetect` lists them); the "
       "board file gives the board's. Empty with line names: every chip is searched.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.lights_chip = n.as<std::string>();
       }},
      {"outputs.lights.green",
       KeyType::text,
       "light-running",
       0,
       0,
       {},
       "The green lamp's line: its offset on the chip (a number) or its line name.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         set_lamp_line(c.lights.green, n.as<std::string>());
       }},
      {"outputs.lights.amber",
       KeyType::text,
       "light-degraded",
       0,
       0,
       {},
       "The amber lamp's line: its offset on the chip (a number) or its line name.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         set_lamp_line(c.lights.amber, n.as<std::string>());
       }},
      {"outputs.lights.red",
       KeyType::text,
       "light-fault",
       0,
       0,
       {},
       "The red lamp's line: its offset on the chip (a number) or its line name.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         set_lamp_line(c.lights.red, n.as<std::string>());
       }},
      {"outputs.lights.blue",
       KeyType::text,
       "light-degraded",
       0,
       0,
       {},
       "The blue lamp's line: its offset on the chip (a number) or its line name.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         set_lamp_line(c.lights.blue, n.as<std::string>());
       }},
      {"outputs.lights.active_low",
       KeyType::boolean,
       "false",
       0,
       0,
       {},
       "The lamps light when their pins are low (e.g. relay modules); the kernel inverts.",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.lights_active_low = n.as<bool>();
       }},
      {"outputs.lights.slow_blink_ms",
       KeyType::integer,
       "1000",
       100,
       10000,
       {},
       "Period of the slow blink (booting, one or no hand, output fault).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.lights.blink.slow_ms = n.as<int>();
       }},
      {"outputs.lights.fast_blink_ms",
       KeyType::integer,
       "250",
       40,
       5000,
       {},
       "Period of the fast blink (controller heartbeat lost).",
       [](DaemonConfig& c, const YAML::Node& n, const std::filesystem::path&) {
         c.lights.blink.fast_ms = n.as<int>();
       }},
  };
  return keys;
}

const char* type_name(const KeySpec& spec) {
  switch (spec.type) {
    case KeyType::boolean:
      return "boolean (true or false)";
    case KeyType::integer:
      return "integer";
    case KeyType::number:
      return "number";
    case KeyType::text:
      return "text";
    case KeyType::path:
      return "path";
    case KeyType::vec3:
      return "list of 3 numbers";
    case KeyType::choice:
      return "one of";
    case KeyType::zones:
      return "list of zones";
    case KeyType::address_list:
      return "list of IPv4 addresses or networks";
  }
  return "value";
}

std::string format_range(const KeySpec& spec) {
  std::ostringstream out;
  if (spec.type == KeyType::integer || spec.type == KeyType::number || spec.type == KeyType::vec3) {
    out << spec.min << " to " << spec.max;
  } else if (spec.type == KeyType::choice) {
    for (std::size_t i = 0; i < spec.choices.size(); ++i) out << (i ? ", " : "") << spec.choices[i];
  }
  return out.str();
}

bool is_number(const YAML::Node& node, double& value) {
  if (!node.IsScalar()) return false;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return std::isfinite(value);
}

// Returns the problem text, or an empty string when the node is a valid value for the key.
std::string check_value(const KeySpec& spec, const YAML::Node& node) {
  double value = 0;
  const std::string expected = std::string("expected ") + type_name(spec) +
                               (format_range(spec).empty() ? "" : " " + format_range(spec));
  switch (spec.type) {
    case KeyType::boolean:
      try {
        node.as<bool>();
        return node.IsScalar() ? "" : "not a boolean (" + expected + ")";
      } catch (const YAML::Exception&) {
        return "'" + node.Scalar() + "' is not a boolean (" + expected + ")";
      }
    case KeyType::integer:
      if (!is_number(node, value) || value != std::floor(value)) {
        return "'" + (node.IsScalar() ? node.Scalar() : std::string("?")) +
               "' is not an integer (" + expected + ")";
      }
      break;
    case KeyType::number:
      if (!is_number(node, value)) {
        return "'" + (node.IsScalar() ? node.Scalar() : std::string("?")) + "' is not a number (" +
               expected + ")";
      }
      break;
    case KeyType::text:
    case KeyType::path:
      return node.IsScalar() ? "" : "not a single value (" + expected + ")";
    case KeyType::choice:
      if (node.IsScalar()) {
        for (const auto& choice : spec.choices) {
          if (node.Scalar() == choice) return "";
        }
      }
      return "'" + (node.IsScalar() ? node.Scalar() : std::string("?")) + "' is not allowed (" +
             expected + ")";
    case KeyType::zones:
      if (!node.IsSequence()) return "not a list (" + expected + ")";
      for (std::size_t i = 0; i < node.size(); ++i) {
        const YAML::Node& zone = node[i];
        const std::string which = "zone " + std::to_string(i + 1);
        if (!zone.IsMap() || !zone["name"] || !zone["name"].IsScalar()) {
          return which + " has no name (expected {name, min: [x, y, z], max: [x, y, z]})";
        }
        for (const char* corner : {"min", "max"}) {
          const YAML::Node c = zone[corner];
          bool numbers = c && c.IsSequence() && c.size() == 3;
          for (std::size_t k = 0; numbers && k < 3; ++k) numbers = is_number(c[k], value);
          if (!numbers)
            return which + " '" + zone["name"].Scalar() + "': " + corner +
                   " is not 3 numbers (expected [x, y, z] in metres)";
        }
        for (std::size_t k = 0; k < 3; ++k) {
          if (zone["min"][k].as<double>() > zone["max"][k].as<double>()) {
            return which + " '" + zone["name"].Scalar() + "': min is above max on axis " +
                   "xyz"[k] + " (expected min <= max)";
          }
        }
      }
      return "";
    case KeyType::address_list:
      if (!node.IsSequence()) return "not a list (" + expected + ", e.g. [192.168.1.0/24])";
      for (std::size_t i = 0; i < node.size(); ++i) {
        if (!node[i].IsScalar() || !drivers::modbus::parse_allow_rule(node[i].Scalar())) {
          return "entry " + std::to_string(i + 1) + " '" +
                 (node[i].IsScalar() ? node[i].Scalar() : std::string("?")) +
                 "' is not an IPv4 address or network (expected e.g. 192.168.1.20 or "
                 "192.168.1.0/24)";
        }
      }
      return "";
    case KeyType::vec3:
      if (!node.IsSequence() || node.size() != 3) return "not 3 numbers (" + expected + ")";
      for (std::size_t i = 0; i < 3; ++i) {
        if (!is_number(node[i], value) || value < spec.min || value > spec.max) {
          return "element " + std::to_string(i) + " is out of range (" + expected + ")";
        }
      }
      return "";
  }
  if (value < spec.min || value > spec.max) {
    std::ostringstream out;
    out << value << " is out of range (" << expected << ")";
    return out.str();
  }
  return "";
}

void collect(const YAML::Node& node, const std::string& prefix,
             std::vector<std::pair<std::string, YAML::Node>>& leaves,
             std::vector<ConfigProblem>& problems) {
  for (const auto& entry : node) {
    const std::string name = entry.first.Scalar();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    if (entry.second.IsMap()) {
      collect(entry.second, key, leaves, problems);
    } else {
      leaves.emplace_back(key, entry.second);
    }
  }
}

}  // namespace

ConfigError::ConfigError(std::filesystem::path file, std::vector<ConfigProblem> problems)
    : std::runtime_error([&] {
        std::ostringstream out;
        for (std::size_t i = 0; i < problems.size(); ++i) {
          const auto& p = problems[i];
          out << (i ? "\n" : "") << file.string();
          if (p.line > 0) out << ':' << p.line << ':' << p.column;
          out << ": " << (p.key.empty() ? "" : p.key + ": ") << p.problem;
        }
        return out.str();
      }()),
      problems_(std::move(problems)) {}

namespace {

std::string yaml_text_of(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

// Stores every leaf that passes its checks, remembering its text; the rest become problems.
void apply_leaves(const std::vector<std::pair<std::string, YAML::Node>>& leaves,
                  const std::filesystem::path& base, DaemonConfig& config,
                  std::vector<ConfigProblem>& problems, const std::string& origin) {
  for (const auto& [key, node] : leaves) {
    const KeySpec* spec = find_key(key);
    // A board's problems name the board file in `origin`; its lines are not the config's.
    const int line = origin.empty() ? node.Mark().line + 1 : 0;
    const int column = origin.empty() ? node.Mark().column + 1 : 0;
    if (spec == nullptr) {
      problems.push_back(
          {line, column, origin + key, "unknown key (see docs/config.md for the keys)"});
      continue;
    }
    if (node.IsNull()) continue;  // an empty value keeps the default
    if (auto problem = check_value(*spec, node); !problem.empty()) {
      problems.push_back({line, column, origin + key, problem});
      continue;
    }
    try {
      spec->store(config, node, base);
      config.values[key] = yaml_text_of(node);
    } catch (const std::invalid_argument& e) {
      problems.push_back({line, column, origin + key, e.what()});  // a value only its key can judge
    }
  }
}

// A board file's values under the configuration keys they are the defaults of.
std::vector<std::pair<std::string, YAML::Node>> board_leaves(const YAML::Node& board) {
  std::vector<std::pair<std::string, YAML::Node>> leaves;
  const auto add = [&leaves](const std::string& key, const YAML::Node& node) {
    if (node && node.IsScalar() && !node.Scalar().empty()) leaves.emplace_back(key, node);
  };
  const YAML::Node gpio = board["gpio"];
  if (gpio) {
    add("outputs.lights.chip", gpio["chip_label"]);
    const YAML::Node lights = gpio["lights"];
    if (lights) {
      // An RGB light's blue channel is on the degraded line (docs/lights.md, Wiring).
      add("outputs.lights.green", lights["running"]);
      add("outputs.lights.amber", lights["degraded"]);
      add("outputs.lights.blue", lights["degraded"]);
      add("outputs.lights.red", lights["fault"]);
    }
  }
  if (board["console"]) {
    add("console.device", board["console"]["uart"]);
    add("console.baud", board["console"]["baud"]);
  }
  if (board["can"]) add("outputs.can.interface", board["can"]["interface"]);
  if (board["rs485"]) add("outputs.modbus.rtu.device", board["rs485"]["port"]);
  return leaves;
}

// Reads board/<name>.yaml into `config`; its problems name the board file.
void apply_board(const std::string& name, DaemonConfig& config,
                 std::vector<ConfigProblem>& problems) {
  if (name.empty() || name.find_first_of("/\\") != std::string::npos || name[0] == '.') {
    problems.push_back({0, 0, "board",
                        "'" + name + "' is not a board name (expected e.g. " +
                            "raspberry-pi-4; the files are in " + board_dir().string() + ")"});
    return;
  }
  const std::filesystem::path file = board_dir() / (name + ".yaml");
  YAML::Node board;
  try {
    board = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    problems.push_back({0, 0, "board",
                        "no board '" + name + "': " + file.string() +
                            " does not exist (expected one of the files in " +
                            board_dir().string() + ")"});
    return;
  } catch (const YAML::Exception& e) {
    problems.push_back({0, 0, "board", file.string() + ": " + e.what()});
    return;
  }
  if (!board.IsMap()) {
    problems.push_back({0, 0, "board", file.string() + " is not a map (expected a board file)"});
    return;
  }
  config.board = name;
  apply_leaves(board_leaves(board), file.parent_path(), config, problems, "board " + name + ": ");
}

}  // namespace

std::filesystem::path board_dir() { return share_dir() / "board"; }

const std::string& embedded_default_yaml() {
  static const std::string text =
      "outputs:\n"
      "  modbus:\n"
      "    tcp:\n"
      "      enabled: true\n"
      "      address: 127.0.0.1\n"
      "      port: 1502\n"
      "      write_allowlist: [127.0.0.1]\n";
  return text;
}

DaemonConfig parse_config(const std::string& yaml_text, const std::filesystem::path& file_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file_name,
                      {{e.mark.line + 1, e.mark.column + 1, "", "YAML syntax error: " + e.msg}});
  }
  DaemonConfig config;
  config.source = file_name;
  if (root.IsNull()) return config;
  if (!root.IsMap()) {
    throw ConfigError(file_name, {{root.Mark().line + 1, root.Mark().column + 1, "",
                                   "the file must be a map of sections (expected e.g. cameras:)"}});
  }
  std::vector<std::pair<std::string, YAML::Node>> leaves;
  std::vector<ConfigProblem> problems;
  collect(root, "", leaves, problems);
  // The board's values first, so every key of the file overrides them.
  const YAML::Node board = root["board"];
  if (board && board.IsScalar() && !board.Scalar().empty()) {
    apply_board(board.Scalar(), config, problems);
  }
  apply_leaves(leaves, file_name.parent_path(), config, problems, "");
  if (!config.recognition_model.empty() && !std::filesystem::exists(config.recognition_model)) {
    problems.push_back({0, 0, "recognition.model",
                        config.recognition_model.string() +
                            " does not exist (expected a model written by handgrid train)"});
  }
  if (!config.replay_recording.empty() &&
      !std::filesystem::exists(config.replay_recording / "recording.yaml")) {
    problems.push_back({0, 0, "cameras.replay.recording",
                        config.replay_recording.string() +
                            " holds no recording.yaml (expected a handgrid-recording/1 folder)"});
  }
  if (!problems.empty()) throw ConfigError(file_name, std::move(problems));
  return config;
}

drivers::StatusLightsConfig status_lights_config(const DaemonConfig& config) {
  drivers::StatusLightsConfig lights = config.lights;
  for (drivers::LineSpec* lamp : {&lights.green, &lights.amber, &lights.red, &lights.blue}) {
    lamp->chip = config.lights_chip;
    lamp->active_low = config.lights_active_low;
  }
  return lights;
}

DaemonConfig load_config(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) {
    throw ConfigError(file, {{0, 0, "", "cannot read the file (expected a readable YAML file)"}});
  }
  std::stringstream text;
  text << in.rdbuf();
  return parse_config(text.str(), file);
}

std::string config_reference_markdown() {
  std::ostringstream out;
  out << "# handgridd configuration reference\n\n"
      << "Generated by `handgridd --config-reference` from the schema in "
         "`daemon/config/config_schema.cpp`. Keys are nested YAML maps; `a.b` means\n"
         "`a:` then `b:` inside it. An empty value keeps the default.\n\n"
      << "SIGHUP, and the console's `config set`, validate the new values first and keep running\n"
         "on the old ones when they are invalid. A key marked *live* then takes its new value at\n"
         "once; a key marked *restart* keeps its old value until the daemon is restarted\n"
         "(`systemctl restart handgridd`), and the daemon says which keys are waiting.\n\n"
      << "| key | type | default | range | on reload | description |\n"
         "|---|---|---|---|---|---|\n";
  for (const auto& s : schema()) {
    out << "| `" << s.key << "` | " << type_name(s) << " | `" << s.default_text << "` | "
        << format_range(s) << " | " << (s.change == KeyChange::live ? "live" : "restart") << " | "
        << s.help << " |\n";
  }
  out << "\n## Boards\n\n"
         "`board: NAME` reads `share/handgrid/board/NAME.yaml` (the files of `board/`) before the\n"
         "rest of the file, and its values become the defaults of these keys; a key set in the\n"
         "configuration file overrides the board's value.\n\n"
         "| board file | key |\n|---|---|\n"
         "| gpio.chip_label | `outputs.lights.chip` |\n"
         "| gpio.lights.running | `outputs.lights.green` |\n"
         "| gpio.lights.degraded | `outputs.lights.amber`, `outputs.lights.blue` |\n"
         "| gpio.lights.fault | `outputs.lights.red` |\n"
         "| console.uart (when not empty) | `console.device` |\n"
         "| console.baud | `console.baud` |\n"
         "| can.interface | `outputs.can.interface` |\n"
         "| rs485.port (when not empty) | `outputs.modbus.rtu.device` |\n\n"
         "The board file's camera port paths, CAN bit rate and `restart_ms` are for the udev\n"
         "rules and the network set-up the package installs, not for handgridd.\n";
  return out.str();
}

std::vector<std::pair<std::string, KeyChange>> changed_keys(const DaemonConfig& before,
                                                            const DaemonConfig& after) {
  std::vector<std::pair<std::string, KeyChange>> changed;
  for (const auto& spec : schema()) {
    const auto a = config_value(before, spec.key);
    const auto b = config_value(after, spec.key);
    if (a != b) changed.emplace_back(spec.key, spec.change);
  }
  return changed;
}

std::optional<std::string> config_value(const DaemonConfig& config, const std::string& key) {
  const KeySpec* spec = find_key(key);
  if (spec == nullptr) return std::nullopt;
  const auto found = config.values.find(key);
  return found != config.values.end() ? found->second : std::string(spec->default_text);
}

std::vector<std::string> config_keys() {
  std::vector<std::string> keys;
  for (const auto& spec : schema()) keys.emplace_back(spec.key);
  return keys;
}

std::string yaml_with_value(const std::string& yaml_text, const std::string& key,
                            const std::string& value_text) {
  if (find_key(key) == nullptr) {
    throw std::invalid_argument("no key '" + key + "' (see docs/config.md for the keys)");
  }
  YAML::Node root = yaml_text.empty() ? YAML::Node(YAML::NodeType::Map) : YAML::Load(yaml_text);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::ParserException& e) {
    throw std::invalid_argument("'" + value_text + "' is not a YAML value: " + e.msg);
  }
  // Walk (and create) the maps of the key's path, then set its leaf.
  std::vector<std::string> parts;
  std::stringstream path(key);
  for (std::string part; std::getline(path, part, '.');) parts.push_back(part);
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node child = chain.back()[parts[i]];
    if (!child.IsMap()) child = YAML::Node(YAML::NodeType::Map);
    chain.push_back(child);
  }
  chain.back()[parts.back()] = value;
  for (std::size_t i = chain.size() - 1; i > 0; --i) chain[i - 1][parts[i - 1]] = chain[i];
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace handgrid::daemon
