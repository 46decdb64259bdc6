// Every configuration key is declared here once, with its type, default, range and description;
// validation and the reference page are generated from this table.
#include "daemon/config/daemon_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <deque>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace handgrid::daemon {
namespace {

enum class KeyType { boolean, integer, number, text, path, vec3, choice, zones };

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
};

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
  static const std::vector<KeySpec> keys = with_v4l2_camera_keys(declared_keys());
  return keys;
}

const std::vector<KeySpec>& declared_keys() {
  static const std::vector<KeySpec> keys = {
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
  const std::filesystem::path base = file_name.parent_path();
  for (const auto& [key, node] : leaves) {
    const KeySpec* spec = nullptr;
    for (const auto& s : schema()) {
      if (key == s.key) spec = &s;
    }
    const int line = node.Mark().line + 1, column = node.Mark().column + 1;
    if (spec == nullptr) {
      problems.push_back({line, column, key, "unknown key (see docs/config.md for the keys)"});
      continue;
    }
    if (node.IsNull()) continue;  // an empty value keeps the default
    if (auto problem = check_value(*spec, node); !problem.empty()) {
      problems.push_back({line, column, key, problem});
      continue;
    }
    try {
      spec->store(config, node, base);
    } catch (const std::invalid_argument& e) {
      problems.push_back({line, column, key, e.what()});  // a value only its key can judge
    }
  }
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
      << "| key | type | default | range | description |\n|---|---|---|---|---|\n";
  for (const auto& s : schema()) {
    out << "| `" << s.key << "` | " << type_name(s) << " | `" << s.default_text << "` | "
        << format_range(s) << " | " << s.help << " |\n";
  }
  return out.str();
}

}  // namespace handgrid::daemon
