// File handling of the calibrate subcommands; the computation is in algorithms/calibration.
#include "cli/commands/calibrate_inputs.hpp"

#include "algorithms/calibration/board_text.hpp"
#include "daemon/console/calibrate_capture.hpp"
#include "drivers/camera/v4l2/v4l2_camera.hpp"
#include "formats/calibration_file.hpp"
#include "formats/recording.hpp"

#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace handgrid::cli {

calibration::BoardSpec board_from(const CommandLine& cli) {
  calibration::BoardText text;
  text.board = cli.get("board");
  text.square_mm = cli.get_double("square-mm", 2.0, 500.0);
  if (cli.has("marker-mm")) text.marker_mm = cli.get_double("marker-mm", 1.0, 500.0);
  text.dictionary = cli.get("dictionary");
  std::string error;
  const calibration::BoardSpec board = calibration::board_from_text(text, error);
  // Name the options as the integrator typed them.
  for (const auto& [word, option] : {std::pair<std::string, std::string>{"board ", "--board "},
                                     {"square size ", "--square-mm "},
                                     {"marker size ", "--marker-mm "},
                                     {"dictionary ", "--dictionary "}}) {
    if (error.rfind(word, 0) == 0) error = option + error.substr(word.size());
  }
  if (!error.empty()) throw UsageError(error);
  return board;
}

void add_board_options(CommandLine& cli, const char* default_square_mm) {
  cli.option("board", "SPEC",
             "the target: COLSxROWS inner corners of a chessboard, or charuco:COLSxROWS squares "
             "of a ChArUco board",
             "9x6")
      .option("square-mm", "MM", "side of one printed square, measured", default_square_mm)
      .option("marker-mm", "MM", "ChArUco: side of one printed marker, measured")
      .option("dictionary", "NAME", "ChArUco: the boards' ArUco dictionary", "DICT_5X5_100");
}

calibration::DeskBoardPlacement placement_from(const CommandLine& cli) {
  calibration::DeskBoardPlacement placement;
  const std::string text = cli.get("origin-m");
  std::istringstream in(text);
  char comma1 = 0, comma2 = 0;
  cv::Vec3d& p = placement.first_corner_m;
  if (!(in >> p[0] >> comma1 >> p[1] >> comma2 >> p[2]) || comma1 != ',' || comma2 != ',' ||
      !in.eof()) {
    throw UsageError("--origin-m " + text +
                     ": expected X,Y,Z in metres, the board's first corner in the desk frame, "
                     "e.g. 0.2,0.1,0.003 (z is the board's thickness)");
  }
  placement.yaw_rad = cli.get_double("yaw-deg", -360.0, 360.0) * CV_PI / 180.0;
  return placement;
}

std::vector<std::filesystem::path> image_files(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw std::runtime_error(dir.string() +
                             " is not a folder (expected a folder of board images, one per view)");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (entry.is_regular_file() &&
        (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp")) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    throw std::runtime_error(dir.string() +
                             " holds no .png, .jpg or .bmp images (capture the board into it)");
  }
  return files;
}

cv::Mat read_image_file(const std::filesystem::path& file) {
  const cv::Mat image = cv::imread(file.string(), cv::IMREAD_COLOR);
  if (image.empty()) {
    throw std::runtime_error(file.string() +
                             ": cannot be read as an image (expected PNG or JPEG; re-capture it)");
  }
  return image;
}

void write_intrinsics(const std::filesystem::path& file, const CameraIntrinsics& intrinsics) {
  const std::filesystem::path temporary = file.string() + ".part";
  {
    cv::FileStorage storage(temporary.string(),
                            cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!storage.isOpened()) {
      throw std::runtime_error(file.string() + ": cannot be written (check the folder exists)");
    }
    storage << "camera" << intrinsics.camera;
    storage << "image_width" << intrinsics.image_size.width;
    storage << "image_height" << intrinsics.image_size.height;
    storage << "K" << cv::Mat(intrinsics.calibration.K);
    storage << "D" << cv::Mat(intrinsics.calibration.D).reshape(1, 1);
    storage << "rms_px" << intrinsics.rms_px;
  }
  std::filesystem::rename(temporary, file);
}

CameraIntrinsics read_intrinsics(const std::filesystem::path& file) {
  const std::string fix = " (expected the file `handgrid calibrate intrinsics` writes; run it)";
  cv::FileStorage storage;
  try {
    storage.open(file.string(), cv::FileStorage::READ);
  } catch (const cv::Exception& error) {
    throw std::runtime_error(file.string() + ": cannot be parsed: " + error.err + fix);
  }
  if (!storage.isOpened()) throw std::runtime_error(file.string() + ": cannot be opened" + fix);
  CameraIntrinsics intrinsics;
  cv::Mat K, D;
  storage["K"] >> K;
  storage["D"] >> D;
  intrinsics.image_size = {static_cast<int>(storage["image_width"]),
                           static_cast<int>(storage["image_height"])};
  if (K.rows != 3 || K.cols != 3 || D.total() != 5 || intrinsics.image_size.area() <= 0) {
    throw std::runtime_error(file.string() + ": lacks K (3x3), D (1x5) or the image size" + fix);
  }
  storage["camera"] >> intrinsics.camera;
  intrinsics.rms_px = static_cast<double>(storage["rms_px"]);
  K.convertTo(K, CV_64F);
  D.convertTo(D, CV_64F);
  intrinsics.calibration.K = cv::Matx33d(K);
  for (int i = 0; i < 5; ++i) intrinsics.calibration.D[i] = D.at<double>(i);
  return intrinsics;
}

cv::Mat grab_live_frame(const std::string& device, const std::string& mode_text) {
  const std::optional<drivers::CaptureMode> mode = drivers::parse_capture_mode(mode_text);
  if (!mode) {
    throw UsageError("--mode " + mode_text +
                     ": expected FORMAT WIDTHxHEIGHT@FPS, e.g. \"yuyv 640x480@30\" (see "
                     "`handgrid cams`)");
  }
  drivers::V4l2CameraConfig config;
  config.device = device;
  config.mode = *mode;
  drivers::V4l2Camera camera(
      config, [](const std::string& line) { std::cerr << "handgrid calibrate: " << line << "\n"; });
  camera.start();
  // The first second of frames: automatic exposure and white balance settle meanwhile.
  const auto settled = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  drivers::CameraFrame frame;
  cv::Mat image;
  while (image.empty() || std::chrono::steady_clock::now() < settled) {
    const drivers::CaptureStatus status = camera.next(frame, std::chrono::seconds(3));
    if (status != drivers::CaptureStatus::frame) {
      throw std::runtime_error(device + ": no frame within 3 s (check `handgrid cams " + device +
                               "` lists it and offers --mode " + mode_text + ")");
    }
    cv::Mat gray;
    if (!daemon::frame_to_gray(frame, gray)) {
      throw std::runtime_error(device + ": delivers a pixel format calibration cannot read");
    }
    if (frame.format == drivers::PixelFormat::bgr24) {
      image = frame.image.clone();
    } else {
      cv::cvtColor(gray, image, cv::COLOR_GRAY2BGR);
    }
  }
  camera.stop();
  return image;
}

std::vector<cv::Mat> frame_pair_from(const CommandLine& cli, std::vector<std::string>* names) {
  std::vector<cv::Mat> images;
  if (cli.has("device0") || cli.has("device1")) {
    if (!cli.has("device0") || !cli.has("device1")) {
      throw UsageError("give both cameras: --device0 and --device1");
    }
    for (const char* option : {"device0", "device1"}) {
      images.push_back(grab_live_frame(cli.get(option), cli.get("mode")));
      if (names != nullptr) names->push_back(cli.get(option));
    }
    return images;
  }
  if (cli.has("recording")) {
    if (cli.has("image0") || cli.has("image1")) {
      throw UsageError("give either --recording or --image0/--image1, not both");
    }
    const formats::RecordingReader recording = formats::RecordingReader::open(cli.get("recording"));
    const long long frame =
        cli.get_int("frame", 0, static_cast<long long>(recording.frames().size()) - 1);
    for (std::size_t camera = 0; camera < 2; ++camera) {
      images.push_back(recording.read_image(camera, frame));
      if (names != nullptr) names->push_back(recording.image_path(camera, frame).string());
    }
    return images;
  }
  if (!cli.has("image0") || !cli.has("image1")) {
    throw UsageError(
        "give both cameras' images of the same instant: --image0 and --image1, or "
        "--recording DIR --frame N");
  }
  for (const char* option : {"image0", "image1"}) {
    images.push_back(read_image_file(cli.get(option)));
    if (names != nullptr) names->push_back(cli.get(option));
  }
  return images;
}

void write_calibration_atomically(const std::filesystem::path& file, const RigCalibration& rig) {
  const std::filesystem::path temporary = file.string() + ".part.yaml";
  formats::write_calibration(temporary, rig);
  std::filesystem::rename(temporary, file);
}

}  // namespace handgrid::cli
