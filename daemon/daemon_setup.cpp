// Wiring from configuration to cameras and tracker.
#include "daemon/daemon_setup.hpp"

#include "base/install_paths.hpp"
#include "daemon/diagnostics/holding_camera.hpp"
#include "drivers/camera/replay/replay_camera.hpp"
#include "drivers/camera/v4l2/v4l2_camera.hpp"
#include "formats/calibration_file.hpp"
#include "formats/model_file.hpp"
#include "formats/skin_model_file.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace handgrid::daemon {

DaemonConfig resolve_config(const std::string& explicit_file) {
  if (!explicit_file.empty()) return load_config(explicit_file);
  const auto installed = config_dir() / "handgrid.yaml";
  if (std::filesystem::exists(installed)) return load_config(installed);
  return parse_config(embedded_default_yaml(), {});
}

tracker::TrackerConfig tracker_config_from(const DaemonConfig& config) {
  tracker::TrackerConfig t;
  t.grid.origin_m = config.grid_origin_m;
  t.grid.size_m = config.grid_size_m;
  t.grid.step_m = config.grid_step_m;
  t.grid.hand_cube_m = config.hand_cube_m;
  t.scale_level = config.scale_level;
  t.skin_threshold = static_cast<float>(config.skin_threshold);
  t.cell_prior = static_cast<float>(config.cell_prior);
  t.left_shoulder_m = config.left_shoulder_m;
  t.right_shoulder_m = config.right_shoulder_m;
  t.palm_offset_m = config.palm_offset_m;
  return t;
}

tracker::SkinModel skin_model_from(const DaemonConfig& config) {
  if (config.skin_model.empty()) return tracker::SkinModel::default_model();
  return formats::read_skin_model(config.skin_model);
}

namespace {

// Recognition needs a model; the embedded default uses the one the build trained, and runs
// without recognition (saying so) when that was not built.
RecognitionSetup recognition_setup(const DaemonConfig& config, std::string& description) {
  if (!config.recognition_enabled) {
    description = "recognition off (recognition.enabled is false)";
    return {};
  }
  const std::filesystem::path model_file = config.recognition_model.empty()
                                               ? share_dir() / "tower-task.model.yaml"
                                               : config.recognition_model;
  if (!std::filesystem::exists(model_file)) {
    description = "recognition off: no model at " + model_file.string() +
                  " (make one with handgrid train, or set recognition.model)";
    return {};
  }
  RecognitionSetup setup;
  setup.model =
      std::make_unique<const recognition::RecognitionModel>(formats::read_model(model_file));
  for (const auto& zone : config.zones) {
    setup.zones.push_back({zone.name, zone.min_m, zone.max_m});
  }
  setup.options.max_latency_s = config.recognition_max_latency_s;
  description = "recognition with " + model_file.string();
  return setup;
}

struct CameraSetup {
  std::vector<std::unique_ptr<drivers::Camera>> cameras;
  RigCalibration calibration;
  std::string description;
  int fps = 30;  // nominal frame-pair rate, for recordings
};

// The two USB cameras and their calibration, whose image size must be the one they stream.
CameraSetup v4l2_setup(const DaemonConfig& config) {
  const std::filesystem::path calibration_file =
      !config.v4l2_calibration.empty() ? config.v4l2_calibration
      : config.source.empty()          ? config_dir() / "calibration.yaml"
                                       : config.source.parent_path() / "calibration.yaml";
  if (!std::filesystem::exists(calibration_file)) {
    throw std::runtime_error("cameras.v4l2.calibration: " + calibration_file.string() +
                             " does not exist (the V4L2 cameras need the rig's calibration.yaml; "
                             "see docs/cameras.md)");
  }
  CameraSetup setup;
  setup.calibration = formats::read_calibration(calibration_file);
  if (setup.calibration.cameras.size() != config.v4l2_cameras.size()) {
    throw std::runtime_error(calibration_file.string() + " calibrates " +
                             std::to_string(setup.calibration.cameras.size()) +
                             " cameras; cameras.v4l2 has 2");
  }
  std::ostringstream description;
  description << "V4L2 cameras";
  for (std::size_t i = 0; i < config.v4l2_cameras.size(); ++i) {
    const auto& camera = config.v4l2_cameras[i];
    if (camera.mode.width != setup.calibration.image_width ||
        camera.mode.height != setup.calibration.image_height) {
      throw std::runtime_error(
          "cameras.v4l2.cam" + std::to_string(i) + ": " + std::to_string(camera.mode.width) + "x" +
          std::to_string(camera.mode.height) + " is not the calibrated size " +
          std::to_string(setup.calibration.image_width) + "x" +
          std::to_string(setup.calibration.image_height) + " of " + calibration_file.string());
    }
    // The tracker takes YUYV as captured and MJPEG decoded to I420 at its scale level.
    drivers::V4l2CameraConfig native = camera;
    native.native = true;
    setup.cameras.push_back(std::make_unique<drivers::V4l2Camera>(native));
    description << (i ? ", " : " ") << camera.device.string() << " ("
                << drivers::capture_mode_text(camera.mode) << ")";
  }
  description << ", calibration " << calibration_file.string();
  setup.description = description.str();
  setup.fps = static_cast<int>(std::lround(config.v4l2_cameras[0].mode.fps));
  return setup;
}

// ", cam1 holding after 90 frames (cameras.replay.hold_after_frames) for 1500 ms", or nothing.
std::string hold_description(const DaemonConfig& config) {
  if (config.replay_hold_after_frames == 0) return {};
  std::string text = ", ";
  if (config.replay_hold_camera >= 0)
    text += "cam" + std::to_string(config.replay_hold_camera) + " ";
  text += "holding after " + std::to_string(config.replay_hold_after_frames) +
          " frames (cameras.replay.hold_after_frames)";
  if (config.replay_hold_for_us > 0) {
    text += " for " + std::to_string(config.replay_hold_for_us / 1000) + " ms";
  }
  return text;
}

CameraSetup replay_setup(const DaemonConfig& config) {
  const std::filesystem::path recording_dir = config.replay_recording.empty()
                                                  ? share_dir() / "recordings" / "sim-default"
                                                  : config.replay_recording;
  auto recording = std::make_shared<const formats::RecordingReader>(
      formats::RecordingReader::open(recording_dir));
  auto clock = std::make_shared<const drivers::ReplayClock>();
  std::vector<std::unique_ptr<drivers::Camera>> cameras;
  for (std::size_t i = 0; i < recording->info().cameras.size(); ++i) {
    std::unique_ptr<drivers::Camera> camera = std::make_unique<drivers::ReplayCamera>(
        recording, i,
        drivers::ReplayOptions{config.replay_loop, config.replay_recorded_speed, true}, clock);
    if (config.replay_hold_after_frames > 0 &&
        (config.replay_hold_camera < 0 || config.replay_hold_camera == static_cast<int>(i))) {
      camera =
          std::make_unique<HoldingCamera>(std::move(camera), config.replay_hold_after_frames,
                                          std::chrono::microseconds(config.replay_hold_for_us));
    }
    cameras.push_back(std::move(camera));
  }
  std::ostringstream description;
  description << "replay of " << recording_dir.string() << " (" << recording->frames().size()
              << " frame pairs at " << recording->info().fps << " fps"
              << (config.replay_loop ? ", looping" : "") << hold_description(config) << ")";
  return {std::move(cameras), recording->calibration(), description.str(), recording->info().fps};
}

}  // namespace

RunningPipeline make_pipeline(const DaemonConfig& config, const PipelineOptions& options) {
  CameraSetup cameras =
      config.camera_backend == CameraBackend::v4l2 ? v4l2_setup(config) : replay_setup(config);
  PipelineOptions pipeline_options = options;
  pipeline_options.pairing_tolerance_us = config.pairing_tolerance_us;
  pipeline_options.camera_lost_after_us = config.camera_lost_after_us;

  std::ostringstream description;
  description << cameras.description << ", config "
              << (config.source.empty() ? std::string("embedded default") : config.source.string());
  std::string recognition_description;
  RecognitionSetup recognition = recognition_setup(config, recognition_description);
  description << "; " << recognition_description;
  RunningPipeline running;
  running.recognising = recognition.model != nullptr;
  RecordingOptions recording;
  recording.directory = config.recording_directory;
  recording.max_bytes = config.recording_max_bytes;
  recording.min_free_bytes = config.recording_min_free_bytes;
  recording.encoding =
      config.recording_png ? formats::ImageEncoding::png : formats::ImageEncoding::jpeg;
  auto recorder = std::make_unique<FieldRecorder>(recording, cameras.calibration, cameras.fps);
  running.pipeline = std::make_unique<TrackingPipeline>(
      std::move(cameras.cameras), cameras.calibration, tracker_config_from(config),
      pipeline_options, std::move(recognition), std::move(recorder), skin_model_from(config));
  running.description = description.str();
  return running;
}

}  // namespace handgrid::daemon
