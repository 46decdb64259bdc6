// RecordingReader on recordings written by hand, one defect each.
#include "formats/recording.hpp"

#include "tests/formats/format_test_support.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

namespace handgrid::formats {
namespace {

using test::format_error_of;
using test::kCalibrationFixture;
using test::ScratchDir;

constexpr std::string_view kRecordingYaml =
    "format: handgrid-recording/1\n"
    "fps: 60\n"
    "width: 640\n"
    "height: 480\n"
    "cameras: [cam0, cam1]\n"
    "calibration: calibration.yaml\n"
    "frames: frames.csv\n"
    "truth: truth.csv\n";

constexpr std::string_view kFramesCsv = "frame,t_us\n0,0\n1,16667\n2,33333\n";

constexpr std::string_view kTruthHeader =
    "frame,t_us,left_x,left_y,left_z,right_x,right_y,right_z,left_action,right_action\n";

constexpr std::string_view kTruthCsv =
    "frame,t_us,left_x,left_y,left_z,right_x,right_y,right_z,left_action,right_action\n"
    "0,0,0.5,0.1,0.05,,,,idle,idle\n"
    "1,16667,0.5,0.1,0.05,1.1,0.2,0.05,idle,reach_cube\n"
    "2,33333,0.5,0.1,0.05,1.1,0.2,0.05,idle,reach_cube\n";

std::string replaced(std::string_view text, std::string_view from, std::string_view to) {
  std::string result(text);
  const std::size_t at = result.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) result.replace(at, from.size(), to);
  return result;
}

// A valid recording without images; tests then spoil one file.
void write_recording(const ScratchDir& dir) {
  dir.write("recording.yaml", kRecordingYaml);
  dir.write("calibration.yaml", kCalibrationFixture);
  dir.write("frames.csv", kFramesCsv);
  dir.write("truth.csv", kTruthCsv);
}

TEST(FormatsRecordingReader, OpensHandWrittenRecording) {
  const ScratchDir dir;
  write_recording(dir);
  const RecordingReader reader = RecordingReader::open(dir.path());
  EXPECT_EQ(reader.info().fps, 60);
  EXPECT_EQ(reader.info().cameras, (std::vector<std::string>{"cam0", "cam1"}));
  EXPECT_EQ(reader.info().truth, "truth.csv");
  EXPECT_EQ(reader.calibration().cameras.size(), 2u);
  EXPECT_EQ(reader.calibration().cameras[1].t, cv::Vec3d(0.1, 0.45, 1.25));
  ASSERT_EQ(reader.frames().size(), 3u);
  EXPECT_EQ(reader.frames()[2].t_us, 33333);
  ASSERT_EQ(reader.truth().size(), 3u);
  EXPECT_FALSE(reader.truth()[0].right_m.has_value());
  EXPECT_EQ(reader.truth()[1].right_action, Action::reach_cube);
}

TEST(FormatsRecordingReader, AcceptsUnknownKeys) {
  const ScratchDir dir;
  write_recording(dir);
  dir.write("recording.yaml", std::string(kRecordingYaml) +
                                  "camera_model: sim-v2\n"
                                  "exposure: {cam0: 8000, cam1: 8000}\n");
  EXPECT_EQ(RecordingReader::open(dir.path()).frames().size(), 3u);
}

TEST(FormatsRecordingReader, TruthIsOptional) {
  const ScratchDir dir;
  write_recording(dir);
  dir.write("recording.yaml", replaced(kRecordingYaml, "truth: truth.csv\n", ""));
  const RecordingReader reader = RecordingReader::open(dir.path());
  EXPECT_FALSE(reader.info().truth.has_value());
  EXPECT_TRUE(reader.truth().empty());
}

TEST(FormatsRecordingReader, RejectsMissingDirectory) {
  const ScratchDir dir;
  EXPECT_EQ(format_error_of([&] { RecordingReader::open(dir / "absent"); }),
            (dir / "absent").string() +
                ": is not a directory (expected a handgrid-recording/1 directory)");
}

TEST(FormatsRecordingReader, RejectsMissingRecordingYaml) {
  const ScratchDir dir;
  EXPECT_EQ(format_error_of([&] { RecordingReader::open(dir.path()); }),
            (dir / "recording.yaml").string() +
                ": does not exist (expected a handgrid-recording/1 recording.yaml)");
}

TEST(FormatsRecordingReader, RejectsWrongFormat) {
  const ScratchDir dir;
  write_recording(dir);
  const auto file =
      dir.write("recording.yaml", replaced(kRecordingYaml, "recording/1", "recording/2"));
  EXPECT_EQ(
      format_error_of([&] { RecordingReader::open(dir.path()); }),
      file.string() +
          ":1: format 'handgrid-recording/2' is not supported (expected handgrid-recording/1)");
}

TEST(FormatsRecordingReader, RejectsMissingFormat) {
  const ScratchDir dir;
  write_recording(dir);
  const auto file =
      dir.write("recording.yaml", replaced(kRecordingYaml, "format: handgrid-recording/1\n", ""));
  EXPECT_EQ(format_error_of([&] { RecordingReader::open(dir.path()); }),
            file.string() + ": missing key format (expected handgrid-recording/1)");
}

TEST(FormatsRecordingReader, RejectsMissingKey) {
  const ScratchDir dir;
  write_recording(dir);
  const auto file = dir.write("recording.yaml", replaced(kRecordingYaml, "height: 480\n", ""));
  EXPECT_EQ(format_error_of([&] { RecordingReader::open(dir.path()); }),
            file.string() + ": missing key height (expected the image height in pixels)");
}

TEST(FormatsRecordingReader, RejectsBadFps) {
  const ScratchDir dir;
  write_recording(dir);
  const auto file = dir.write("recording.yaml", replaced(kRecordingYaml, "fps: 60", "fps: 60x"));
  EXPECT_EQ(
      format_error_of([&] { RecordingReader::open(dir.path()); }),
      file.string() +
          ":2: fps '60x' is not a positive integer (expected the nominal frame-pair rate in Hz)");
}

TEST(FormatsRecordingReader, RejectsCamerasThatAreNotAList) {
  const ScratchDir dir;
  write_recording(dir);
  const auto file = dir.write("recording.yaml",
                              replaced(kRecordingYaml, "cameras: [cam0, cam1]", "cameras: cam0"));
  EXPECT_EQ(format_error_of([&] { RecordingReader::open(dir.path()); }),
            file.string() +
                ":5: cameras is not a non-empty list (expected a list of camera folder names such "
                "as [cam0, cam1])");
}

TEST(FormatsRecordingReader, RejectsYamlThatIsNotAMapping) {
  const ScratchDir dir;
  write_recording(dir);
  const auto file = dir.write("recording.yaml", "- format\n- fps\n");
  EXPECT_EQ(
      format_error_of([&] { RecordingReader::open(dir.path()); }),
      file.string() + ": is not a YAML mapping (expected a handgrid-recording/1 recording.yaml)");
}

TEST(FormatsRecordingReader, RejectsCameraCountMismatch) {
  const ScratchDir dir;
  write_recording(dir);
  dir.write("recording.yaml",
            replaced(kRecordingYaml, "cameras: [cam0, cam1]", "cameras: [cam0, cam1, cam2]"));
  EXPECT_EQ(format_error_of([&] { RecordingReader::open(dir.path()); }),
            (dir / "calibration.yaml").string() +
                ": calibrates 2 cameras but recording.yaml lists 3 (expected one calibration per "
                "camera in recording.yaml)");
}

TEST(FormatsRecordingReader, RejectsImageWidthMismatch) {
  const ScratchDir dir;
  write_recording(dir);
  dir.write("recording.yaml", replaced(kRecordingYaml, "width: 640", "width: 800"));
  EXPECT_EQ(format_error_of([&] { RecordingReader::open(dir.path()); }),
            (dir / "calibration.yaml").string() +
                ":3: image_width 640 does not match width 800 in recording.yaml (expected the "
                "recording's image size)");
}

TEST(FormatsRecordingReader, RejectsImageHeightMismatch) {
  const ScratchDir dir;
  write_recording(dir);
  dir.write("recording.yaml", replaced(kRecordingYaml, "height: 480", "height: 600"));
  EXPECT_EQ(format_error_of([&] { RecordingReader::open(dir.path()); }),
            (dir / "calibration.yaml").string() +
                ":4: image_height 480 does not match height 600 in recording.yaml (expected the "
                "recording's image size)");
}

TEST(FormatsRecordingReader, RejectsMissingCalibration) {
  const ScratchDir dir;
  write_recording(dir);
  std::filesystem::remove(dir / "calibration.yaml");
  const std::string message = format_error_of([&] { RecordingReader::open(dir.path()); });
  EXPECT_TRUE(
      message.starts_with((dir / "calibration.yaml").string() + ": does not exist (expected"))
      << message;
}

TEST(FormatsRecordingReader, RejectsBadFramesFile) {
  const ScratchDir dir;
  write_recording(dir);
  const auto file = dir.write("frames.csv", "frame,t_us\n0,0\n1,16667\n3,33333\n");
  EXPECT_EQ(
      format_error_of([&] { RecordingReader::open(dir.path()); }),
      file.string() +
          ":4: frame 3 is out of sequence (expected 2, frames numbered consecutively from 0)");
}

TEST(FormatsRecordingReader, RejectsTruthWithOtherTimes) {
  const ScratchDir dir;
  write_recording(dir);
  const auto file = dir.write("truth.csv", replaced(kTruthCsv, "1,16667,", "1,16000,"));
  EXPECT_EQ(format_error_of([&] { RecordingReader::open(dir.path()); }),
            file.string() +
                ":3: frame 1 at t_us 16000 does not match frame 1 at t_us 16667 in frames.csv "
                "(expected the frames and times of frames.csv)");
}

TEST(FormatsRecordingReader, RejectsTruthWithOtherRowCount) {
  const ScratchDir dir;
  write_recording(dir);
  const auto file =
      dir.write("truth.csv", std::string(kTruthHeader) + "0,0,0.5,0.1,0.05,,,,idle,idle\n");
  EXPECT_EQ(format_error_of([&] { RecordingReader::open(dir.path()); }),
            file.string() + ": has 1 rows but frames.csv has 3 (expected one row per frame pair)");
}

TEST(FormatsRecordingReader, ReadImageRejectsMissingImage) {
  const ScratchDir dir;
  write_recording(dir);
  const RecordingReader reader = RecordingReader::open(dir.path());
  EXPECT_EQ(format_error_of([&] { reader.read_image(1, 2); }),
            (dir / "cam1" / "000002.png").string() +
                ": does not exist, nor does 000002.jpg (expected one image per camera per frame)");
}

TEST(FormatsRecordingReader, ReadImageRejectsWrongSize) {
  const ScratchDir dir;
  write_recording(dir);
  std::filesystem::create_directories(dir / "cam0");
  const auto file = dir / "cam0" / "000000.png";
  ASSERT_TRUE(cv::imwrite(file.string(), cv::Mat(240, 320, CV_8UC3, cv::Scalar(1, 2, 3))));
  const RecordingReader reader = RecordingReader::open(dir.path());
  EXPECT_EQ(format_error_of([&] { reader.read_image(0, 0); }),
            file.string() + ": is 320x240 (expected 640x480 as in recording.yaml)");
}

TEST(FormatsRecordingReader, ReadImageRejectsGreyImage) {
  const ScratchDir dir;
  write_recording(dir);
  std::filesystem::create_directories(dir / "cam0");
  const auto file = dir / "cam0" / "000001.png";
  ASSERT_TRUE(cv::imwrite(file.string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(7))));
  const RecordingReader reader = RecordingReader::open(dir.path());
  EXPECT_EQ(format_error_of([&] { reader.read_image(0, 1); }),
            file.string() + ": has 1 channels of 8 bits (expected an 8-bit 3-channel image)");
}

TEST(FormatsRecordingReader, ReadImageRejectsUndecodableImage) {
  const ScratchDir dir;
  write_recording(dir);
  const auto file = dir.write("cam1/000000.jpg", "this is not a JPEG");
  const RecordingReader reader = RecordingReader::open(dir.path());
  EXPECT_EQ(format_error_of([&] { reader.read_image(1, 0); }),
            file.string() + ": cannot be decoded (expected an 8-bit 3-channel PNG or JPEG)");
}

}  // namespace
}  // namespace handgrid::formats
