// recording.yaml names the other files of the recording, so each name is checked to be a plain
// non-empty text before anything is opened with it.
#include "formats/recording_info_file.hpp"

#include "formats/text_file.hpp"
#include "formats/yaml_fields.hpp"

#include <algorithm>

namespace handgrid::formats {
namespace {

constexpr std::string_view kExpectedFile = "a handgrid-recording/1 recording.yaml";
constexpr std::string_view kCamerasExpected = "a list of camera folder names such as [cam0, cam1]";

std::string file_name(const YamlMap& map, const std::string& key) {
  const std::string name = map.text(key, "a file name within the recording");
  if (name.empty()) {
    map.fail(map.required(key, ""), key + " is empty (expected a file name within the recording)");
  }
  return name;
}

std::vector<std::string> read_cameras(const YamlMap& root) {
  const YAML::Node list = root.required("cameras", kCamerasExpected);
  if (!list.IsSequence() || list.size() == 0) {
    root.fail(list,
              "cameras is not a non-empty list (expected " + std::string(kCamerasExpected) + ")");
  }
  std::vector<std::string> cameras;
  for (const YAML::Node& node : list) {
    std::string camera = yaml_scalar(node, "camera", root.file(), kCamerasExpected);
    if (camera.empty() || std::find(cameras.begin(), cameras.end(), camera) != cameras.end()) {
      root.fail(node, "camera '" + camera + "' is empty or repeated (expected " +
                          std::string(kCamerasExpected) + ", each once)");
    }
    cameras.push_back(std::move(camera));
  }
  return cameras;
}

}  // namespace

RecordingInfo read_recording_info(const std::filesystem::path& file) {
  const YamlMap root = YamlMap::load(file, kExpectedFile);
  const std::string format = root.text("format", kRecordingFormat);
  if (format != kRecordingFormat) {
    root.fail(root.required("format", ""), "format '" + format + "' is not supported (expected " +
                                               std::string(kRecordingFormat) + ")");
  }
  RecordingInfo info;
  info.fps = root.positive_integer("fps", "the nominal frame-pair rate in Hz");
  info.width = root.positive_integer("width", "the image width in pixels");
  info.height = root.positive_integer("height", "the image height in pixels");
  info.cameras = read_cameras(root);
  info.calibration = file_name(root, "calibration");
  info.frames = file_name(root, "frames");
  if (root.has("truth")) info.truth = file_name(root, "truth");
  return info;
}

void write_recording_info(const std::filesystem::path& file, const RecordingInfo& info) {
  YAML::Emitter yaml;
  yaml << YAML::BeginMap;
  yaml << YAML::Key << "format" << YAML::Value << std::string(kRecordingFormat);
  yaml << YAML::Key << "fps" << YAML::Value << info.fps;
  yaml << YAML::Key << "width" << YAML::Value << info.width;
  yaml << YAML::Key << "height" << YAML::Value << info.height;
  yaml << YAML::Key << "cameras" << YAML::Value << YAML::Flow << info.cameras;
  yaml << YAML::Key << "calibration" << YAML::Value << info.calibration;
  yaml << YAML::Key << "frames" << YAML::Value << info.frames;
  if (info.truth) yaml << YAML::Key << "truth" << YAML::Value << *info.truth;
  yaml << YAML::EndMap;

  std::ofstream out = create_text_file(file);
  out << yaml.c_str() << '\n';
  finish_text_file(out, file);
}

}  // namespace handgrid::formats
