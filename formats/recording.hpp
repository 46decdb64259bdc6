// handgrid-recording/1: a directory of frame pairs with calibration and optional truth
// (formats.md). The reader validates everything but the images up front; the writer streams, so
// a long field recording never sits in memory.
#pragma once

#include "algorithms/geometry/camera_model.hpp"
#include "formats/frames_file.hpp"
#include "formats/truth_file.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace handgrid::formats {

struct RecordingInfo {
  int fps = 60;
  int width = 640;
  int height = 480;
  std::vector<std::string> cameras{"cam0", "cam1"};
  std::string calibration = "calibration.yaml";
  std::string frames = "frames.csv";
  std::optional<std::string> truth;  // file name, when the recording has ground truth
};

enum class ImageEncoding { png, jpeg };

class RecordingReader {
 public:
  // Reads recording.yaml, calibration, frames.csv and truth (when named); checks that the
  // calibration matches the image size and camera count and that t_us is monotonic.
  static RecordingReader open(const std::filesystem::path& dir);

  const std::filesystem::path& dir() const { return dir_; }
  const RecordingInfo& info() const { return info_; }
  const RigCalibration& calibration() const { return calibration_; }
  const std::vector<FrameStamp>& frames() const { return frames_; }
  const std::vector<TruthRow>& truth() const { return truth_; }  // empty without truth

  // Path of one image, .png or .jpg, whichever exists. Throws FormatError when neither does.
  std::filesystem::path image_path(std::size_t camera, std::int64_t frame) const;
  // 8-bit BGR image of one camera for one frame; throws FormatError naming the image when it is
  // missing, undecodable or of the wrong size.
  cv::Mat read_image(std::size_t camera, std::int64_t frame) const;

 private:
  std::filesystem::path dir_;
  RecordingInfo info_;
  RigCalibration calibration_;
  std::vector<FrameStamp> frames_;
  std::vector<TruthRow> truth_;
};

class RecordingWriter {
 public:
  // Creates dir (which must be empty or absent), writes recording.yaml and calibration.yaml.
  // Throws std::invalid_argument when info and calibration disagree (camera count, image size)
  // and FormatError when dir is not empty or cannot be written.
  RecordingWriter(const std::filesystem::path& dir, const RecordingInfo& info,
                  const RigCalibration& calibration, ImageEncoding encoding = ImageEncoding::png);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  // One image per camera, in calibration order; frames are numbered from 0 in call order.
  // frames.csv is flushed after every row so that a crash loses at most the frame being written.
  // Throws std::invalid_argument for the wrong image count, size or type, or a t_us that is
  // negative or not after the previous frame's.
  void write_frame(std::int64_t t_us, const std::vector<cv::Mat>& images);
  // Only for recordings whose info names a truth file; rows go in frame order from 0.
  void write_truth(const TruthRow& row);
  std::int64_t frames_written() const { return next_frame_; }

 private:
  std::filesystem::path dir_;
  RecordingInfo info_;
  ImageEncoding encoding_;
  std::ofstream frames_csv_;
  std::ofstream truth_csv_;
  std::int64_t next_frame_ = 0;
  std::int64_t last_t_us_ = -1;
  std::int64_t truth_rows_written_ = 0;
};

}  // namespace handgrid::formats
