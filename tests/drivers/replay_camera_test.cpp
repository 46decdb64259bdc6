// The replay back end against a small recording written with the recording writer.
#include "drivers/camera/replay/replay_camera.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

namespace handgrid::drivers {
namespace {

std::filesystem::path make_recording(const std::string& name, int frames) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("replay_" + name);
  std::filesystem::remove_all(dir);
  formats::RecordingInfo info;
  info.fps = 50;
  info.width = 32;
  info.height = 24;
  RigCalibration rig;
  rig.image_width = 32;
  rig.image_height = 24;
  rig.cameras.resize(2);
  formats::RecordingWriter writer(dir, info, rig);
  for (int i = 0; i < frames; ++i) {
    // Each image carries its frame index and camera in its pixels so the test can tell them apart.
    writer.write_frame(i * 20000, {cv::Mat(24, 32, CV_8UC3, cv::Scalar(i, 0, 10)),
                                   cv::Mat(24, 32, CV_8UC3, cv::Scalar(i, 1, 20))});
  }
  return dir;
}

TEST(ReplayCamera, DeliversFramesInOrderWithRecordedTimes) {
  auto recording = std::make_shared<const formats::RecordingReader>(
      formats::RecordingReader::open(make_recording("order", 3)));
  ReplayCamera camera(recording, 1, {false, false}, std::make_shared<const ReplayClock>());
  camera.start();
  CameraFrame frame;
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(camera.next(frame, std::chrono::milliseconds(10)), CaptureStatus::frame);
    EXPECT_EQ(frame.t_us, i * 20000);
    EXPECT_EQ(frame.sequence, i);
    EXPECT_EQ(frame.image.at<cv::Vec3b>(0, 0), cv::Vec3b(i, 1, 20));
  }
  EXPECT_EQ(camera.next(frame, std::chrono::milliseconds(10)), CaptureStatus::finished);
  EXPECT_EQ(camera.name(), "replay:cam1");
}

// What the console's `cams` and the health state machine read: streaming with the frames
// delivered while started, and nothing to report (never "lost") before start and after stop.
TEST(ReplayCamera, HealthCountsDeliveredFramesWhileStarted) {
  auto recording = std::make_shared<const formats::RecordingReader>(
      formats::RecordingReader::open(make_recording("health", 3)));
  ReplayCamera camera(recording, 0, {false, false}, std::make_shared<const ReplayClock>());
  EXPECT_EQ(camera.health().state, CameraState::unknown);
  camera.start();
  CameraFrame frame;
  ASSERT_EQ(camera.next(frame, std::chrono::milliseconds(10)), CaptureStatus::frame);
  ASSERT_EQ(camera.next(frame, std::chrono::milliseconds(10)), CaptureStatus::frame);
  const CameraHealth health = camera.health();
  EXPECT_EQ(health.state, CameraState::streaming);
  EXPECT_EQ(health.frames, 2u);
  EXPECT_EQ(health.detail, "replaying cam0 as fast as it is taken");
  camera.stop();
  EXPECT_EQ(camera.health().state, CameraState::unknown);
  EXPECT_EQ(camera.health().frames, 2u);
}

TEST(ReplayCamera, LoopingKeepsTimeMonotonic) {
  auto recording = std::make_shared<const formats::RecordingReader>(
      formats::RecordingReader::open(make_recording("loop", 2)));
  ReplayCamera camera(recording, 0, {true, false}, std::make_shared<const ReplayClock>());
  camera.start();
  CameraFrame frame;
  std::vector<std::int64_t> times;
  for (int i = 0; i < 5; ++i) {
    ASSERT_EQ(camera.next(frame, std::chrono::milliseconds(10)), CaptureStatus::frame);
    times.push_back(frame.t_us);
  }
  // Two frames 20 ms apart, then one nominal period (20 ms at 50 fps) before the next pass.
  EXPECT_EQ(times, (std::vector<std::int64_t>{0, 20000, 40000, 60000, 80000}));
}

TEST(ReplayCamera, RecordedSpeedNeverDeliversAFrameBeforeItsCaptureTime) {
  auto recording = std::make_shared<const formats::RecordingReader>(
      formats::RecordingReader::open(make_recording("paced", 3)));
  auto clock = std::make_shared<const ReplayClock>();
  ReplayCamera camera(recording, 0, {false, true}, clock);
  camera.start();
  CameraFrame frame;
  for (int i = 0; i < 3; ++i) {
    CaptureStatus status;
    do {
      status = camera.next(frame, std::chrono::milliseconds(5));
    } while (status == CaptureStatus::timeout);
    ASSERT_EQ(status, CaptureStatus::frame);
    EXPECT_GE(std::chrono::steady_clock::now() - clock->start(),
              std::chrono::microseconds(frame.t_us));
  }
  EXPECT_EQ(frame.t_us, 40000);
}

// A reader slower than the recorded rate gets the frame due now, not the oldest it missed, as
// from a live camera that overwrote its buffers: both cameras of a replay stay on their shared
// clock however slowly they are read, so their frames still pair.
TEST(ReplayCamera, RecordedSpeedSkipsFramesOverdueForASlowReader) {
  auto recording = std::make_shared<const formats::RecordingReader>(
      formats::RecordingReader::open(make_recording("overdue", 10)));
  auto clock = std::make_shared<const ReplayClock>();
  ReplayCamera camera(recording, 0, {false, true}, clock);
  camera.start();
  // Frames every 20 ms: at 130 ms frames 0-6 are due and only frame 6 is not yet overdue.
  std::this_thread::sleep_until(clock->start() + std::chrono::milliseconds(130));
  CameraFrame frame;
  ASSERT_EQ(camera.next(frame, std::chrono::milliseconds(10)), CaptureStatus::frame);
  const auto read_at = std::chrono::steady_clock::now() - clock->start();
  // A test woken late may be given a later frame, but never one not due when it was read.
  EXPECT_GE(frame.t_us, 120'000);
  EXPECT_LE(frame.t_us, 20'000 * (read_at / std::chrono::milliseconds(20)));
  EXPECT_EQ(frame.sequence, frame.t_us / 20'000) << "the skipped frames are a sequence gap";
  EXPECT_EQ(frame.image.at<cv::Vec3b>(0, 0)[0], frame.t_us / 20'000);
  EXPECT_EQ(camera.health().dropped, static_cast<std::uint64_t>(frame.sequence));
  EXPECT_EQ(camera.health().frames, 1u);
}

TEST(ReplayCamera, StoppedCameraReportsLost) {
  auto recording = std::make_shared<const formats::RecordingReader>(
      formats::RecordingReader::open(make_recording("stopped", 1)));
  ReplayCamera camera(recording, 0, {}, std::make_shared<const ReplayClock>());
  CameraFrame frame;
  EXPECT_EQ(camera.next(frame, std::chrono::milliseconds(1)), CaptureStatus::lost);
}

}  // namespace
}  // namespace handgrid::drivers
