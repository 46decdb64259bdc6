// Field recording: what the recorder writes reads back with the recording reader, both bounds
// stop it with a message that says which, and the console's `record` drives it on the replay.
#include "daemon/recording/field_recorder.hpp"
#include "daemon/console/command_interpreter.hpp"
#include "daemon/console/record_command.hpp"
#include "daemon/daemon_setup.hpp"
#include "formats/recording.hpp"
#include "tests/test_time_scale.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <thread>

namespace handgrid::daemon {
namespace {

const std::filesystem::path kSimDefault =
    HANDGRID_BUILD_DIR "/share/handgrid/recordings/sim-default";

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("field_recorder_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

RigCalibration small_rig() {
  RigCalibration rig;
  rig.image_width = 64;
  rig.image_height = 48;
  rig.cameras.resize(2);
  return rig;
}

// A 64x48 frame whose colour carries the frame index, in one of the camera formats.
drivers::CameraFrame frame_of(int index, int camera, drivers::PixelFormat format) {
  const cv::Mat bgr(48, 64, CV_8UC3, cv::Scalar(2 * index, 100 + 50 * camera, 60));
  drivers::CameraFrame frame;
  frame.format = format;
  frame.t_us = 1'000'000 + index * 33'333;
  if (format == drivers::PixelFormat::bgr24) frame.image = bgr;
  if (format == drivers::PixelFormat::yuv420)
    cv::cvtColor(bgr, frame.image, cv::COLOR_BGR2YUV_I420);
  return frame;
}

bool wait_until(const std::function<bool()>& done) {
  const auto deadline =
      std::chrono::steady_clock::now() + handgrid::test::scaled(std::chrono::seconds(60));
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

TEST(FieldRecorder, WritesARecordingTheReaderReadsBack) {
  RecordingOptions options;
  options.directory = fresh_dir("read_back");
  options.encoding = formats::ImageEncoding::png;
  options.queue_pairs = 4;
  FieldRecorder recorder(options, small_rig(), 30);
  EXPECT_FALSE(recorder.wants_full_size());
  const std::string started = recorder.start();
  ASSERT_EQ(started.rfind("recording to ", 0), 0u) << started;
  EXPECT_TRUE(recorder.wants_full_size());
  const int pairs = 90;  // three seconds at 30 fps
  for (int i = 0; i < pairs; ++i) {
    // Waits for room so that none is dropped; the daemon's loop would drop instead.
    ASSERT_TRUE(wait_until([&] { return recorder.status().pairs_written + 4 > std::uint64_t(i); }));
    recorder.offer(1'000'000 + i * 33'333, frame_of(i, 0, drivers::PixelFormat::bgr24),
                   frame_of(i, 1, drivers::PixelFormat::yuv420));
  }
  // A frame of the wrong size (a camera still shrinking) is skipped, not written.
  drivers::CameraFrame small;
  small.image = cv::Mat(24, 32, CV_8UC3, cv::Scalar::all(0));
  recorder.offer(5'000'000, small, small);
  const std::string stopped = recorder.stop();
  EXPECT_NE(stopped.find("recorded 90 frame pairs"), std::string::npos) << stopped;
  EXPECT_NE(stopped.find("0 dropped, 1 skipped"), std::string::npos) << stopped;

  const RecordingStatus status = recorder.status();
  const auto reader = formats::RecordingReader::open(status.folder);
  ASSERT_EQ(reader.frames().size(), std::size_t(pairs));
  EXPECT_EQ(reader.info().fps, 30);
  for (int i = 0; i < pairs; ++i) {
    EXPECT_EQ(reader.frames()[i].t_us, i * 33'333);  // from the first recorded pair
    EXPECT_EQ(reader.read_image(0, i).at<cv::Vec3b>(10, 10), cv::Vec3b(2 * i, 100, 60));
    // Through I420 and back: within the conversion's rounding.
    const cv::Vec3b cam1 = reader.read_image(1, i).at<cv::Vec3b>(10, 10);
    EXPECT_NEAR(cam1[0], 2 * i, 3);
    EXPECT_NEAR(cam1[1], 150, 3);
    EXPECT_NEAR(cam1[2], 60, 3);
  }
  std::uint64_t bytes = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(status.folder)) {
    if (entry.path().extension() == ".png") bytes += entry.file_size();
  }
  EXPECT_EQ(status.bytes_written, bytes);
}

TEST(FieldRecorder, StopsBeforeExceedingMaxBytes) {
  RecordingOptions options;
  options.directory = fresh_dir("max_bytes");
  options.encoding = formats::ImageEncoding::png;
  // Room for the first pair's raw-size estimate (2 x 64 x 48 x 3) and a few small PNGs.
  options.max_bytes = 20'000;
  FieldRecorder recorder(options, small_rig(), 30);
  ASSERT_EQ(recorder.start().rfind("recording to ", 0), 0u);
  for (int i = 0; i < 1000 && recorder.wants_full_size(); ++i) {
    ASSERT_TRUE(wait_until([&] {
      return recorder.status().pairs_written + 1 > std::uint64_t(i) || !recorder.wants_full_size();
    }));
    recorder.offer(i * 33'333, frame_of(i, 0, drivers::PixelFormat::bgr24),
                   frame_of(i, 1, drivers::PixelFormat::bgr24));
  }
  ASSERT_TRUE(wait_until([&] { return !recorder.status().active; }));
  const RecordingStatus status = recorder.status();
  EXPECT_GT(status.pairs_written, 1u);
  EXPECT_LE(status.bytes_written, options.max_bytes);
  EXPECT_NE(status.message.find("reached recording.max_bytes"), std::string::npos)
      << status.message;
  EXPECT_EQ(formats::RecordingReader::open(status.folder).frames().size(), status.pairs_written);
  EXPECT_NE(recorder.stop().find("not recording (last: recording stopped"), std::string::npos);
}

TEST(FieldRecorder, KeepsTheFreeSpaceFloor) {
  // A disk that fills as the recording grows: 10 MB free at first, 1 MB less for every check.
  auto free_now = std::make_shared<std::uint64_t>(10'000'000);
  RecordingOptions options;
  options.directory = fresh_dir("floor");
  options.min_free_bytes = 5'000'000;
  options.free_space = [free_now](const std::filesystem::path&, std::uint64_t& bytes,
                                  std::string&) {
    bytes = *free_now;
    *free_now -= 1'000'000;
    return true;
  };
  FieldRecorder recorder(options, small_rig(), 30);
  ASSERT_EQ(recorder.start().rfind("recording to ", 0), 0u);
  for (int i = 0; i < 100 && recorder.wants_full_size(); ++i) {
    ASSERT_TRUE(wait_until([&] {
      return recorder.status().pairs_written + 1 > std::uint64_t(i) || !recorder.wants_full_size();
    }));
    recorder.offer(i * 33'333, frame_of(i, 0, drivers::PixelFormat::bgr24),
                   frame_of(i, 1, drivers::PixelFormat::bgr24));
  }
  ASSERT_TRUE(wait_until([&] { return !recorder.status().active; }));
  const RecordingStatus status = recorder.status();
  // Checks at 9, 8, 7, 6 MB pass (each keeps 5 MB plus the pair); at 5 MB it stops.
  EXPECT_EQ(status.pairs_written, 4u);
  EXPECT_NE(status.message.find("recording.min_free_bytes keeps 4.8 MiB free"), std::string::npos)
      << status.message;
}

TEST(FieldRecorder, RefusesToStartBelowTheFloorOrWithoutADirectory) {
  RecordingOptions options;
  options.directory = fresh_dir("refuse");
  options.min_free_bytes = 1'000'000'000'000'000;  // no test machine has a petabyte free
  FieldRecorder recorder(options, small_rig(), 30);
  const std::string reply = recorder.start();
  EXPECT_EQ(reply.rfind("not recording: only ", 0), 0u) << reply;
  EXPECT_NE(reply.find("recording.min_free_bytes"), std::string::npos) << reply;
  EXPECT_FALSE(recorder.wants_full_size());

  FieldRecorder unconfigured(RecordingOptions{}, small_rig(), 30);
  EXPECT_NE(unconfigured.start().find("recording.directory is not set"), std::string::npos);
}

TEST(FieldRecorder, ConsoleRecordsTheReplayAfterUnlock) {
  DaemonConfig config;
  config.replay_recording = kSimDefault;
  config.replay_recorded_speed = false;
  config.recognition_enabled = false;
  config.recording_directory = fresh_dir("console");
  RunningPipeline running = make_pipeline(config, {});
  CommandInterpreter console("4711");
  console.add(record_command(*running.pipeline->recorder()));
  EXPECT_NE(console.execute("record start").text.find("locked"), std::string::npos);
  console.execute("unlock 4711");
  running.pipeline->start();
  const std::string started = console.execute("record start").text;
  ASSERT_EQ(started.rfind("recording to ", 0), 0u) << started;
  // A fifth of a second of the 60 fps replay written: enough pairs to check the steps between
  // them, few enough for the JPEG encoder under an emulator (each pair is two encodes).
  ASSERT_TRUE(
      wait_until([&] { return running.pipeline->recorder()->status().pairs_written >= 12; }));
  const std::string stopped = console.execute("record stop").text;
  running.pipeline->stop();
  EXPECT_EQ(stopped.rfind("recorded ", 0), 0u) << stopped;

  const RecordingStatus status = running.pipeline->recorder()->status();
  const auto source = formats::RecordingReader::open(kSimDefault);
  const auto recorded = formats::RecordingReader::open(status.folder);
  EXPECT_EQ(recorded.frames().size(), status.pairs_written);
  EXPECT_EQ(recorded.info().fps, 60);
  EXPECT_EQ(recorded.calibration().cameras[1].K, source.calibration().cameras[1].K);
  // Pairs the writer had no room for are missing; every step is a whole number of the
  // source's 1/60 s periods (recorded times are rounded to microseconds).
  EXPECT_EQ(recorded.frames().front().t_us, 0);
  for (std::size_t i = 1; i < recorded.frames().size(); ++i) {
    const double step_us = recorded.frames()[i].t_us - recorded.frames()[i - 1].t_us;
    const double periods = std::round(step_us / (1e6 / 60));
    EXPECT_GE(periods, 1) << "frame " << i;
    EXPECT_NEAR(step_us, periods * 1e6 / 60, periods) << "frame " << i;
  }
  const cv::Mat image = recorded.read_image(0, 0);
  EXPECT_EQ(image.size(), cv::Size(640, 480));
  EXPECT_EQ(console.execute("record").text.rfind("last recording: ", 0), 0u);
}

}  // namespace
}  // namespace handgrid::daemon
