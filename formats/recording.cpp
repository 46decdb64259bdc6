// The reader checks every cross-file agreement (camera count, image size, truth against frames)
// up front, so that a replay never fails halfway; images are decoded only on request.
#include "formats/recording.hpp"

#include "formats/calibration_file.hpp"
#include "formats/format_error.hpp"
#include "formats/recording_info_file.hpp"
#include "formats/text_file.hpp"

#include <opencv2/imgcodecs.hpp>

#include <stdexcept>
#include <system_error>

namespace handgrid::formats {
namespace {

constexpr int kPngCompressionLevel = 1;  // recording runs at frame rate; size matters less
constexpr int kJpegQuality = 92;

std::string frame_file_stem(std::int64_t frame) {
  std::string digits = std::to_string(frame);
  if (digits.size() < 6) digits.insert(0, 6 - digits.size(), '0');
  return digits;
}

std::string size_text(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

void check_calibration_matches(const std::filesystem::path& calibration_file,
                               const RigCalibration& calibration, const RecordingInfo& info) {
  if (calibration.cameras.size() != info.cameras.size()) {
    throw FormatError(calibration_file, 0,
                      "calibrates " + std::to_string(calibration.cameras.size()) +
                          " cameras but recording.yaml lists " +
                          std::to_string(info.cameras.size()) +
                          " (expected one calibration per camera in recording.yaml)");
  }
  const auto check_size = [&](const char* key, int calibrated, const char* info_key, int value) {
    if (calibrated != value) {
      throw FormatError(calibration_file, calibration_key_line(calibration_file, key),
                        std::string(key) + " " + std::to_string(calibrated) + " does not match " +
                            info_key + " " + std::to_string(value) +
                            " in recording.yaml (expected the recording's image size)");
    }
  };
  check_size("image_width", calibration.image_width, "width", info.width);
  check_size("image_height", calibration.image_height, "height", info.height);
}

void check_truth_matches(const std::filesystem::path& truth_file,
                         const std::vector<TruthRow>& truth, const std::string& frames_name,
                         const std::vector<FrameStamp>& frames) {
  if (truth.size() != frames.size()) {
    throw FormatError(truth_file, 0,
                      "has " + std::to_string(truth.size()) + " rows but " + frames_name + " has " +
                          std::to_string(frames.size()) + " (expected one row per frame pair)");
  }
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i].frame != frames[i].frame || truth[i].t_us != frames[i].t_us) {
      // Rows follow the header without gaps: empty lines are rejected by the CSV reader.
      const int line = static_cast<int>(i) + 2;
      throw FormatError(truth_file, line,
                        "frame " + std::to_string(truth[i].frame) + " at t_us " +
                            std::to_string(truth[i].t_us) + " does not match frame " +
                            std::to_string(frames[i].frame) + " at t_us " +
                            std::to_string(frames[i].t_us) + " in " + frames_name +
                            " (expected the frames and times of " + frames_name + ")");
    }
  }
}

void check_image(const cv::Mat& image, const RecordingInfo& info, std::size_t camera) {
  const std::string which = "RecordingWriter::write_frame: image " + std::to_string(camera) + " ";
  if (image.type() != CV_8UC3) {
    throw std::invalid_argument(which + "is not 8-bit 3-channel BGR");
  }
  if (image.cols != info.width || image.rows != info.height) {
    throw std::invalid_argument(which + "is " + size_text(image.cols, image.rows) +
                                " but the recording is " + size_text(info.width, info.height));
  }
}

}  // namespace

RecordingReader RecordingReader::open(const std::filesystem::path& dir) {
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) {
    throw FormatError(dir, 0, "is not a directory (expected a handgrid-recording/1 directory)");
  }
  RecordingReader reader;
  reader.dir_ = dir;
  reader.info_ = read_recording_info(dir / "recording.yaml");
  const std::filesystem::path calibration_file = dir / reader.info_.calibration;
  reader.calibration_ = read_calibration(calibration_file);
  check_calibration_matches(calibration_file, reader.calibration_, reader.info_);
  reader.frames_ = read_frames(dir / reader.info_.frames);
  if (reader.info_.truth) {
    const std::filesystem::path truth_file = dir / *reader.info_.truth;
    reader.truth_ = read_truth(truth_file);
    check_truth_matches(truth_file, reader.truth_, reader.info_.frames, reader.frames_);
  }
  return reader;
}

std::filesystem::path RecordingReader::image_path(std::size_t camera, std::int64_t frame) const {
  if (camera >= info_.cameras.size() || frame < 0) {
    throw std::out_of_range("RecordingReader::image_path: camera " + std::to_string(camera) +
                            " frame " + std::to_string(frame) + " is outside the recording");
  }
  const std::filesystem::path stem = dir_ / info_.cameras[camera] / frame_file_stem(frame);
  std::error_code error;
  for (const char* extension : {".png", ".jpg"}) {
    std::filesystem::path candidate = stem;
    candidate += extension;
    if (std::filesystem::is_regular_file(candidate, error)) return candidate;
  }
  std::filesystem::path png = stem;
  png += ".png";
  throw FormatError(png, 0,
                    "does not exist, nor does " + frame_file_stem(frame) +
                        ".jpg (expected one image per camera per frame)");
}

cv::Mat RecordingReader::read_image(std::size_t camera, std::int64_t frame) const {
  const std::filesystem::path file = image_path(camera, frame);
  // Unchanged, so that a grey or 16-bit image is reported rather than silently converted.
  const cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) {
    throw FormatError(file, 0, "cannot be decoded (expected an 8-bit 3-channel PNG or JPEG)");
  }
  if (image.type() != CV_8UC3) {
    throw FormatError(file, 0,
                      "has " + std::to_string(image.channels()) + " channels of " +
                          std::to_string(8 * image.elemSize1()) +
                          " bits (expected an 8-bit 3-channel image)");
  }
  if (image.cols != info_.width || image.rows != info_.height) {
    throw FormatError(file, 0,
                      "is " + size_text(image.cols, image.rows) + " (expected " +
                          size_text(info_.width, info_.height) + " as in recording.yaml)");
  }
  return image;
}

RecordingWriter::RecordingWriter(const std::filesystem::path& dir, const RecordingInfo& info,
                                 const RigCalibration& calibration, ImageEncoding encoding)
    : dir_(dir), info_(info), encoding_(encoding) {
  if (info.cameras.empty() || info.fps <= 0 || info.width <= 0 || info.height <= 0) {
    throw std::invalid_argument(
        "RecordingWriter: a recording needs cameras and a positive fps, width and height");
  }
  if (calibration.cameras.size() != info.cameras.size()) {
    throw std::invalid_argument(
        "RecordingWriter: calibration has " + std::to_string(calibration.cameras.size()) +
        " cameras but the recording " + std::to_string(info.cameras.size()));
  }
  if (calibration.image_width != info.width || calibration.image_height != info.height) {
    throw std::invalid_argument("RecordingWriter: calibration image size " +
                                size_text(calibration.image_width, calibration.image_height) +
                                " differs from the recording's " +
                                size_text(info.width, info.height));
  }

  std::error_code error;
  if (std::filesystem::exists(dir, error) &&
      (!std::filesystem::is_directory(dir, error) || !std::filesystem::is_empty(dir, error))) {
    throw FormatError(dir, 0, "exists and is not an empty directory (expected a new recording)");
  }
  std::filesystem::create_directories(dir, error);
  if (error) throw FormatError(dir, 0, "cannot be created: " + error.message());
  write_recording_info(dir / "recording.yaml", info);
  write_calibration(dir / info.calibration, calibration);
  for (const std::string& camera : info.cameras) {
    std::filesystem::create_directory(dir / camera, error);
    if (error) throw FormatError(dir / camera, 0, "cannot be created: " + error.message());
  }
  frames_csv_ = create_text_file(dir / info.frames);
  frames_csv_ << frames_csv_header() << '\n' << std::flush;
  if (info.truth) {
    truth_csv_ = create_text_file(dir / *info.truth);
    truth_csv_ << truth_csv_header() << '\n' << std::flush;
  }
}

RecordingWriter::~RecordingWriter() {
  // Nothing can be reported from here: rows were flushed, and failures thrown, as they were
  // written.
  frames_csv_.close();
  truth_csv_.close();
}

void RecordingWriter::write_frame(std::int64_t t_us, const std::vector<cv::Mat>& images) {
  if (images.size() != info_.cameras.size()) {
    throw std::invalid_argument("RecordingWriter::write_frame: got " +
                                std::to_string(images.size()) + " images for " +
                                std::to_string(info_.cameras.size()) + " cameras");
  }
  for (std::size_t camera = 0; camera < images.size(); ++camera) {
    check_image(images[camera], info_, camera);
  }
  if (t_us < 0 || t_us <= last_t_us_) {
    throw std::invalid_argument("RecordingWriter::write_frame: t_us " + std::to_string(t_us) +
                                " is negative or not after the previous frame's " +
                                std::to_string(last_t_us_));
  }

  const bool png = encoding_ == ImageEncoding::png;
  const std::vector<int> parameters =
      png ? std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, kPngCompressionLevel}
          : std::vector<int>{cv::IMWRITE_JPEG_QUALITY, kJpegQuality};
  for (std::size_t camera = 0; camera < images.size(); ++camera) {
    std::filesystem::path file = dir_ / info_.cameras[camera] / frame_file_stem(next_frame_);
    file += png ? ".png" : ".jpg";
    bool written = false;
    try {
      written = cv::imwrite(file.string(), images[camera], parameters);
    } catch (const cv::Exception& error) {
      throw FormatError(file, 0, "cannot be written: " + error.err);
    }
    if (!written) throw FormatError(file, 0, "cannot be written (expected a writable directory)");
  }

  frames_csv_ << frames_csv_line(FrameStamp{next_frame_, t_us}) << '\n' << std::flush;
  if (!frames_csv_) {
    throw FormatError(dir_ / info_.frames, 0, "could not be written (expected free space)");
  }
  ++next_frame_;
  last_t_us_ = t_us;
}

void RecordingWriter::write_truth(const TruthRow& row) {
  if (!info_.truth) {
    throw std::invalid_argument("RecordingWriter::write_truth: the recording has no truth file");
  }
  if (row.frame != truth_rows_written_) {
    throw std::invalid_argument("RecordingWriter::write_truth: row for frame " +
                                std::to_string(row.frame) + " where frame " +
                                std::to_string(truth_rows_written_) + " comes next");
  }
  truth_csv_ << truth_csv_line(row) << '\n' << std::flush;
  if (!truth_csv_) {
    throw FormatError(dir_ / *info_.truth, 0, "could not be written (expected free space)");
  }
  ++truth_rows_written_;
}

}  // namespace handgrid::formats
