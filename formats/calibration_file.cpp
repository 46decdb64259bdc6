// calibration.yaml through cv::FileStorage. FileStorage reports neither node lines nor, in all
// cases, what went wrong, so keys are located in the text and its exceptions are translated.
#include "formats/calibration_file.hpp"

#include "formats/format_error.hpp"
#include "formats/text_file.hpp"

#include <opencv2/core/persistence.hpp>

#include <regex>
#include <stdexcept>
#include <string>

namespace handgrid::formats {
namespace {

constexpr std::string_view kExpectedFile =
    "an OpenCV YAML calibration (%YAML:1.0) with image_width, image_height and camN_K, camN_D, "
    "camN_R, camN_t";

int key_line_in(std::string_view text, std::string_view key) {
  int line = 1;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string_view rest = text.substr(start, end - start);
    if (rest.starts_with(key)) {
      rest.remove_prefix(key.size());
      const std::size_t colon = rest.find_first_not_of(" \t");
      if (colon != std::string_view::npos && rest[colon] == ':') return line;
    }
    start = end + 1;
    ++line;
  }
  return 0;
}

struct ParseFailure {
  int line = 0;
  std::string problem;
};

// OpenCV 4 raises parser errors with the function name as the description and
// "<file>(<line>): <problem>" in the function field; other errors carry a plain description.
ParseFailure parse_failure(const cv::Exception& error) {
  static const std::regex kLocated(R"(\((\d+)\): (.*))");
  std::smatch match;
  if (error.code == cv::Error::StsParseError && std::regex_search(error.func, match, kLocated)) {
    return {std::stoi(match[1].str()), match[2].str()};
  }
  return {0, error.err};
}

class CalibrationText {
 public:
  CalibrationText(std::filesystem::path file, std::string text)
      : file_(std::move(file)), text_(std::move(text)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw FormatError(file_, key_line_in(text_, key), problem);
  }

  cv::FileNode required(const cv::FileStorage& storage, const std::string& key,
                        std::string_view expected) const {
    cv::FileNode node = storage[key];
    if (node.empty()) {
      throw FormatError(file_, 0,
                        "missing key " + key + " (expected " + std::string(expected) + ")");
    }
    return node;
  }

  int positive_integer(const cv::FileStorage& storage, const std::string& key) const {
    const cv::FileNode node = required(storage, key, "the image size in pixels");
    if (!node.isInt() || static_cast<int>(node) <= 0) {
      fail(key, key + " is not a positive integer (expected the image size in pixels)");
    }
    return static_cast<int>(node);
  }

  template <int Rows, int Cols>
  cv::Matx<double, Rows, Cols> matrix(const cv::FileStorage& storage, const std::string& key,
                                      std::string_view meaning) const {
    const std::string expected = "a " + std::to_string(Rows) + "x" + std::to_string(Cols) +
                                 " !!opencv-matrix, " + std::string(meaning);
    const cv::FileNode node = required(storage, key, expected);
    cv::Mat value;
    try {
      node >> value;
    } catch (const cv::Exception&) {
      value.release();
    }
    if (value.empty()) fail(key, key + " is not a matrix (expected " + expected + ")");
    if (value.rows != Rows || value.cols != Cols || value.channels() != 1) {
      fail(key, key + " is " + std::to_string(value.rows) + "x" + std::to_string(value.cols) +
                    (value.channels() == 1 ? "" : " with several channels") + " (expected " +
                    expected + ")");
    }
    cv::Mat as_double;
    value.convertTo(as_double, CV_64F);
    if (!cv::checkRange(as_double)) {
      fail(key, key + " holds a value that is not finite (expected " + expected + ")");
    }
    return cv::Matx<double, Rows, Cols>(as_double);
  }

 private:
  std::filesystem::path file_;
  std::string text_;
};

std::string camera_key(std::size_t camera, std::string_view part) {
  return "cam" + std::to_string(camera) + "_" + std::string(part);
}

}  // namespace

RigCalibration read_calibration(const std::filesystem::path& file) {
  std::string text = read_text_file(file, kExpectedFile);
  if (text.empty())
    throw FormatError(file, 0, "is empty (expected " + std::string(kExpectedFile) + ")");
  if (!text.starts_with("%YAML")) {
    throw FormatError(
        file, 1, "does not start with %YAML:1.0 (expected " + std::string(kExpectedFile) + ")");
  }
  cv::FileStorage storage;
  try {
    storage.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const cv::Exception& error) {
    const ParseFailure failure = parse_failure(error);
    throw FormatError(
        file, failure.line,
        "cannot be parsed: " + failure.problem + " (expected " + std::string(kExpectedFile) + ")");
  }
  if (!storage.isOpened() || !storage.root().isMap()) {
    throw FormatError(file, 0,
                      "is not an OpenCV YAML file (expected " + std::string(kExpectedFile) + ")");
  }
  const CalibrationText calibration(file, std::move(text));

  RigCalibration rig;
  rig.image_width = calibration.positive_integer(storage, "image_width");
  rig.image_height = calibration.positive_integer(storage, "image_height");
  for (std::size_t camera = 0; !storage[camera_key(camera, "K")].empty(); ++camera) {
    CameraCalibration camera_calibration;
    camera_calibration.K =
        calibration.matrix<3, 3>(storage, camera_key(camera, "K"), "the intrinsic matrix");
    camera_calibration.D = cv::Vec<double, 5>(
        calibration.matrix<1, 5>(storage, camera_key(camera, "D"), "distortion k1 k2 p1 p2 k3")
            .val);
    camera_calibration.R =
        calibration.matrix<3, 3>(storage, camera_key(camera, "R"), "the rotation world -> camera");
    camera_calibration.t = cv::Vec3d(calibration
                                         .matrix<3, 1>(storage, camera_key(camera, "t"),
                                                       "the translation world -> camera in metres")
                                         .val);
    rig.cameras.push_back(camera_calibration);
  }
  if (rig.cameras.empty()) {
    calibration.required(storage, camera_key(0, "K"),
                         "a 3x3 !!opencv-matrix, the intrinsic matrix");
  }
  return rig;
}

void write_calibration(const std::filesystem::path& file, const RigCalibration& rig) {
  if (rig.cameras.empty()) {
    throw std::invalid_argument(
        "write_calibration: the rig has no cameras, which no reader accepts");
  }
  cv::FileStorage storage;
  try {
    storage.open(file.string(), cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception& error) {
    throw FormatError(file, 0, "cannot be created: " + error.err + " (expected a writable path)");
  }
  if (!storage.isOpened())
    throw FormatError(file, 0, "cannot be created (expected a writable path)");
  storage << "image_width" << rig.image_width;
  storage << "image_height" << rig.image_height;
  for (std::size_t camera = 0; camera < rig.cameras.size(); ++camera) {
    const CameraCalibration& calibration = rig.cameras[camera];
    storage << camera_key(camera, "K") << cv::Mat(calibration.K);
    storage << camera_key(camera, "D") << cv::Mat(calibration.D).reshape(1, 1);
    storage << camera_key(camera, "R") << cv::Mat(calibration.R);
    storage << camera_key(camera, "t") << cv::Mat(calibration.t);
  }
  storage.release();
}

int calibration_key_line(const std::filesystem::path& file, std::string_view key) {
  return key_line_in(read_text_file(file, kExpectedFile), key);
}

}  // namespace handgrid::formats
