// RecordingWriter output read back by RecordingReader, and the writer's argument checks.
#include "formats/recording.hpp"

#include "tests/formats/format_test_support.hpp"

#include <gtest/gtest.h>

namespace handgrid::formats {
namespace {

using test::file_text;
using test::format_error_of;
using test::ScratchDir;

constexpr int kWidth = 64;
constexpr int kHeight = 48;

RecordingInfo small_info() {
  RecordingInfo info;
  info.width = kWidth;
  info.height = kHeight;
  info.truth = "truth.csv";
  return info;
}

RigCalibration small_rig() {
  RigCalibration rig;
  rig.image_width = kWidth;
  rig.image_height = kHeight;
  CameraCalibration left;
  left.K = cv::Matx33d(60, 0, 32, 0, 60, 24, 0, 0, 1);
  left.t = cv::Vec3d(-0.85, 0.45, 0.9);
  CameraCalibration right = left;
  right.t = cv::Vec3d(0.1, 0.45, 1.25);
  rig.cameras = {left, right};
  return rig;
}

// Smooth, so that JPEG reproduces it closely; different for every camera and frame.
cv::Mat test_image(int camera, int frame) {
  cv::Mat image(kHeight, kWidth, CV_8UC3);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      image.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<uchar>(2 * x + 20 * frame), static_cast<uchar>(3 * y + 60 * camera),
                    static_cast<uchar>(100 + 10 * frame));
    }
  }
  return image;
}

TruthRow truth_row(std::int64_t frame, std::int64_t t_us) {
  TruthRow row;
  row.frame = frame;
  row.t_us = t_us;
  row.left_m = cv::Vec3d(0.5 + 0.01 * static_cast<double>(frame), 0.1, 0.05);
  if (frame > 0) row.right_m = cv::Vec3d(1.1, 0.2, 0.05);
  row.right_action = Action::reach_cube;
  return row;
}

void write_three_frames(const std::filesystem::path& dir, ImageEncoding encoding) {
  RecordingWriter writer(dir, small_info(), small_rig(), encoding);
  const std::int64_t times_us[] = {0, 16667, 33333};
  for (int frame = 0; frame < 3; ++frame) {
    writer.write_frame(times_us[frame], {test_image(0, frame), test_image(1, frame)});
    writer.write_truth(truth_row(frame, times_us[frame]));
  }
  EXPECT_EQ(writer.frames_written(), 3);
}

void expect_three_frames(const RecordingReader& reader) {
  EXPECT_EQ(reader.info().width, kWidth);
  EXPECT_EQ(reader.info().height, kHeight);
  ASSERT_EQ(reader.calibration().cameras.size(), 2u);
  EXPECT_EQ(reader.calibration().cameras[1].t, cv::Vec3d(0.1, 0.45, 1.25));
  ASSERT_EQ(reader.frames().size(), 3u);
  EXPECT_EQ(reader.frames()[1].t_us, 16667);
  EXPECT_EQ(reader.frames()[2].t_us, 33333);
  ASSERT_EQ(reader.truth().size(), 3u);
  EXPECT_FALSE(reader.truth()[0].right_m.has_value());
  EXPECT_EQ(reader.truth()[2].left_m, cv::Vec3d(0.52, 0.1, 0.05));
  EXPECT_EQ(reader.truth()[2].right_action, Action::reach_cube);
}

TEST(FormatsRecordingRoundTrip, PngImagesComeBackExactly) {
  const ScratchDir dir;
  write_three_frames(dir / "rec", ImageEncoding::png);
  const RecordingReader reader = RecordingReader::open(dir / "rec");
  expect_three_frames(reader);
  EXPECT_EQ(reader.image_path(1, 2), dir / "rec" / "cam1" / "000002.png");
  for (int frame = 0; frame < 3; ++frame) {
    for (int camera = 0; camera < 2; ++camera) {
      const cv::Mat image = reader.read_image(static_cast<std::size_t>(camera), frame);
      ASSERT_EQ(image.type(), CV_8UC3);
      EXPECT_EQ(cv::norm(image, test_image(camera, frame), cv::NORM_INF), 0.0);
    }
  }
}

TEST(FormatsRecordingRoundTrip, JpegImagesComeBackClosely) {
  const ScratchDir dir;
  write_three_frames(dir / "rec", ImageEncoding::jpeg);
  const RecordingReader reader = RecordingReader::open(dir / "rec");
  expect_three_frames(reader);
  EXPECT_EQ(reader.image_path(0, 1), dir / "rec" / "cam0" / "000001.jpg");
  for (int frame = 0; frame < 3; ++frame) {
    for (int camera = 0; camera < 2; ++camera) {
      const cv::Mat image = reader.read_image(static_cast<std::size_t>(camera), frame);
      ASSERT_EQ(image.size(), cv::Size(kWidth, kHeight));
      const double mean_error = cv::norm(image, test_image(camera, frame), cv::NORM_L1) /
                                static_cast<double>(image.total() * 3);
      EXPECT_LT(mean_error, 3.0);
    }
  }
}

TEST(FormatsRecordingRoundTrip, WritesTheDocumentedFiles) {
  const ScratchDir dir;
  write_three_frames(dir / "rec", ImageEncoding::png);
  EXPECT_EQ(file_text(dir / "rec" / "recording.yaml"),
            "format: handgrid-recording/1\n"
            "fps: 60\n"
            "width: 64\n"
            "height: 48\n"
            "cameras: [cam0, cam1]\n"
            "calibration: calibration.yaml\n"
            "frames: frames.csv\n"
            "truth: truth.csv\n");
  EXPECT_EQ(file_text(dir / "rec" / "frames.csv"), "frame,t_us\n0,0\n1,16667\n2,33333\n");
  EXPECT_TRUE(std::filesystem::exists(dir / "rec" / "cam0" / "000002.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "rec" / "calibration.yaml"));
}

TEST(FormatsRecordingRoundTrip, OmitsTruthWhenThereIsNone) {
  const ScratchDir dir;
  RecordingInfo info = small_info();
  info.truth.reset();
  {
    RecordingWriter writer(dir / "rec", info, small_rig());
    writer.write_frame(5, {test_image(0, 0), test_image(1, 0)});
    EXPECT_THROW(writer.write_truth(truth_row(0, 5)), std::invalid_argument);
  }
  EXPECT_EQ(file_text(dir / "rec" / "recording.yaml").find("truth"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "rec" / "truth.csv"));
  const RecordingReader reader = RecordingReader::open(dir / "rec");
  EXPECT_TRUE(reader.truth().empty());
  EXPECT_EQ(reader.frames().at(0).t_us, 5);
}

TEST(FormatsRecordingRoundTrip, FramesAreOnDiskBeforeTheWriterCloses) {
  const ScratchDir dir;
  RecordingWriter writer(dir / "rec", small_info(), small_rig());
  writer.write_frame(0, {test_image(0, 0), test_image(1, 0)});
  EXPECT_EQ(file_text(dir / "rec" / "frames.csv"), "frame,t_us\n0,0\n");
}

TEST(FormatsRecordingWriter, RefusesNonEmptyDirectory) {
  const ScratchDir dir;
  dir.write("rec/notes.txt", "taken\n");
  EXPECT_EQ(
      format_error_of([&] { RecordingWriter(dir / "rec", small_info(), small_rig()); }),
      (dir / "rec").string() + ": exists and is not an empty directory (expected a new recording)");
}

TEST(FormatsRecordingWriter, AcceptsExistingEmptyDirectory) {
  const ScratchDir dir;
  std::filesystem::create_directories(dir / "rec");
  RecordingWriter writer(dir / "rec", small_info(), small_rig());
  EXPECT_EQ(writer.frames_written(), 0);
}

TEST(FormatsRecordingWriter, RejectsCalibrationThatDisagreesWithInfo) {
  const ScratchDir dir;
  RigCalibration one_camera = small_rig();
  one_camera.cameras.pop_back();
  EXPECT_THROW(RecordingWriter(dir / "a", small_info(), one_camera), std::invalid_argument);
  RigCalibration other_size = small_rig();
  other_size.image_width = 640;
  EXPECT_THROW(RecordingWriter(dir / "b", small_info(), other_size), std::invalid_argument);
}

TEST(FormatsRecordingWriter, RejectsBadFrames) {
  const ScratchDir dir;
  RecordingWriter writer(dir / "rec", small_info(), small_rig());
  EXPECT_THROW(writer.write_frame(0, {test_image(0, 0)}), std::invalid_argument);
  EXPECT_THROW(writer.write_frame(0, {test_image(0, 0), cv::Mat(kHeight, kWidth, CV_8UC1)}),
               std::invalid_argument);
  EXPECT_THROW(writer.write_frame(0, {test_image(0, 0), cv::Mat(kWidth, kHeight, CV_8UC3)}),
               std::invalid_argument);
  EXPECT_THROW(writer.write_frame(-1, {test_image(0, 0), test_image(1, 0)}), std::invalid_argument);
  writer.write_frame(100, {test_image(0, 0), test_image(1, 0)});
  EXPECT_THROW(writer.write_frame(100, {test_image(0, 1), test_image(1, 1)}),
               std::invalid_argument);
  EXPECT_EQ(writer.frames_written(), 1);
}

TEST(FormatsRecordingWriter, RejectsTruthOutOfOrder) {
  const ScratchDir dir;
  RecordingWriter writer(dir / "rec", small_info(), small_rig());
  EXPECT_THROW(writer.write_truth(truth_row(1, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace handgrid::formats
