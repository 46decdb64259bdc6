// File handling of the calibrate subcommands; the computation is in algorithms/calibration.
#include "cli/commands/calibrate_inputs.hpp"

#include "algorithms/calibration/charuco_detection.hpp"
#include "formats/calibration_file.hpp"
#include "formats/recording.hpp"

#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace handgrid::cli {

calibration::BoardSpec board_from(const CommandLine& cli) {
  const std::string text = cli.get("board");
  calibration::BoardSpec board;
  const bool charuco = text.rfind("charuco:", 0) == 0;
  int cols = 0, rows = 0;
  char x = 0;
  std::istringstream in(charuco ? text.substr(8) : text);
  const bool parsed =
      static_cast<bool>(in >> cols >> x >> rows) && (x == 'x' || x == 'X') && in.eof();
  if (charuco) {
    if (!parsed || cols < 3 || rows < 3) {
      throw UsageError("--board " + text +
                       ": expected charuco:COLSxROWS with the count of squares, e.g. "
                       "charuco:10x7 (at least 3 each way)");
    }
    board.kind = calibration::BoardKind::charuco;
    board.inner_cols = cols - 1;
    board.inner_rows = rows - 1;
    board.square_m = cli.get_double("square-mm", 2.0, 500.0) / 1000.0;
    if (!cli.has("marker-mm")) {
      throw UsageError("--board " + text +
                       " needs --marker-mm, the printed side of one ArUco marker, measured");
    }
    board.marker_m = cli.get_double("marker-mm", 1.0, 500.0) / 1000.0;
    if (board.marker_m >= board.square_m) {
      throw UsageError("--marker-mm " + cli.get("marker-mm") +
                       " is not smaller than --square-mm: measure a marker's black border, not "
                       "its square");
    }
    const std::string dictionary = cli.get("dictionary");
    const std::optional<int> id = calibration::charuco_dictionary_from_name(dictionary);
    if (!id) {
      throw UsageError("--dictionary " + dictionary + ": not an ArUco dictionary; one of " +
                       calibration::charuco_dictionary_names());
    }
    board.dictionary = *id;
    const int markers = (cols * rows) / 2;
    if (cv::aruco::getPredefinedDictionary(board.dictionary)->bytesList.rows < markers) {
      throw UsageError("--dictionary " + dictionary + " has fewer markers than the " +
                       std::to_string(markers) + " of a " + text +
                       " board: print the board with the dictionary it was generated with");
    }
    return board;
  }
  board.inner_cols = cols;
  board.inner_rows = rows;
  if (!parsed || board.inner_cols < 3 || board.inner_rows < 3 ||
      board.inner_cols == board.inner_rows) {
    throw UsageError("--board " + text +
                     ": expected the inner-corner count as COLSxROWS, e.g. 9x6 for a board of "
                     "10x7 squares (at least 3 each way, and different so its rotation is known), "
                     "or charuco:COLSxROWS squares");
  }
  board.square_m = cli.get_double("square-mm", 2.0, 500.0) / 1000.0;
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

std::vector<cv::Mat> frame_pair_from(const CommandLine& cli, std::vector<std::string>* names) {
  std::vector<cv::Mat> images;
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
