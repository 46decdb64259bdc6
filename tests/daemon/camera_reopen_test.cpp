// The capture thread keeps the daemon running through a lost camera: it reopens the camera with
// back-off, the other camera's frames are tracked alone meanwhile, and pairs resume once frames
// come again.
#include "daemon/pipeline/tracking_pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <thread>

namespace handgrid::daemon {
namespace {

using namespace std::chrono_literals;

// A live camera that is lost until start() has been called `starts_to_recover` times, then
// delivers black 640x480 frames at 30 fps stamped by the monotonic clock, as V4L2 stamps them,
// on the 30 fps ticks: frames of two such cameras taken together pair.
class FlakyCamera : public drivers::Camera {
 public:
  explicit FlakyCamera(int starts_to_recover) : starts_to_recover_(starts_to_recover) {}
  std::string name() const override { return "flaky"; }
  void start() override { ++starts_; }
  void stop() override {}
  drivers::CaptureStatus next(drivers::CameraFrame& out, std::chrono::milliseconds) override {
    if (starts_ < starts_to_recover_) return drivers::CaptureStatus::lost;
    std::this_thread::sleep_for(33ms);
    out.image = cv::Mat::zeros(480, 640, CV_8UC3);
    const auto now_us = std::chrono::duration_cast<std::chrono::microseconds>(
                            std::chrono::steady_clock::now().time_since_epoch())
                            .count();
    out.t_us = (now_us + 16'666) / 33'333 * 33'333;
    out.sequence = sequence_++;
    return drivers::CaptureStatus::frame;
  }
  drivers::CameraHealth health() const override {
    drivers::CameraHealth h;
    h.state =
        starts_ < starts_to_recover_ ? drivers::CameraState::lost : drivers::CameraState::streaming;
    h.reopen_attempts = static_cast<std::uint64_t>(starts_ > 0 ? starts_ - 1 : 0);
    return h;
  }
  int starts() const { return starts_; }

 private:
  const int starts_to_recover_;
  std::atomic<int> starts_{0};
  std::int64_t sequence_ = 0;
};

RigCalibration two_cameras() {
  RigCalibration rig;
  CameraCalibration camera;
  camera.K = cv::Matx33d(500, 0, 320, 0, 500, 240, 0, 0, 1);
  camera.t = {0, 0, 2};
  rig.cameras = {camera, camera};
  return rig;
}

TEST(CameraReopen, ALostCameraIsReopenedWithBackOffAndTrackingResumes) {
  std::vector<std::unique_ptr<drivers::Camera>> cameras;
  cameras.push_back(std::make_unique<FlakyCamera>(1));
  cameras.push_back(std::make_unique<FlakyCamera>(3));  // lost after the first start, twice
  auto* flaky = static_cast<FlakyCamera*>(cameras[1].get());
  PipelineOptions options;
  options.pairing_tolerance_us = 16'667;
  options.max_pairs = 5;
  TrackingPipeline pipeline(std::move(cameras), two_cameras(), tracker::TrackerConfig{}, options);
  pipeline.start();
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (!pipeline.finished() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_TRUE(pipeline.finished()) << "tracking never resumed";
  EXPECT_EQ(flaky->starts(), 3);  // the pipeline's start, then two reopens (0.25 s, 0.5 s)
  const auto health = pipeline.camera_health();
  ASSERT_EQ(health.size(), 2u);
  EXPECT_EQ(health[1].state, drivers::CameraState::streaming);
  EXPECT_EQ(health[1].reopen_attempts, 2u);
  pipeline.stop();
  const PipelineSnapshot& snapshot = pipeline.snapshot();
  // Camera 0 alone for the 0.75 s camera 1 was lost (about 22 frames at 30 fps), then 5 pairs.
  EXPECT_GT(snapshot.single_camera_sets, 5u);
  EXPECT_EQ(snapshot.pairs_processed - snapshot.single_camera_sets, 5u);
  EXPECT_EQ(snapshot.cameras_in_set, 2);
}

// A live camera silent (no frame, still open) for `silent_for`, then delivering like FlakyCamera.
class LateCamera : public drivers::Camera {
 public:
  explicit LateCamera(std::chrono::milliseconds silent_for) : silent_for_(silent_for) {}
  std::string name() const override { return "late"; }
  void start() override { started_ = std::chrono::steady_clock::now(); }
  void stop() override {}
  drivers::CaptureStatus next(drivers::CameraFrame& out,
                              std::chrono::milliseconds timeout) override {
    if (std::chrono::steady_clock::now() < started_ + silent_for_) {
      std::this_thread::sleep_for(std::min(timeout, 20ms));
      return drivers::CaptureStatus::timeout;
    }
    std::this_thread::sleep_for(33ms);
    out.image = cv::Mat::zeros(480, 640, CV_8UC3);
    out.t_us = std::chrono::duration_cast<std::chrono::microseconds>(
                   std::chrono::steady_clock::now().time_since_epoch())
                   .count();
    out.sequence = sequence_++;
    return drivers::CaptureStatus::frame;
  }

 private:
  const std::chrono::milliseconds silent_for_;
  std::chrono::steady_clock::time_point started_;
  std::int64_t sequence_ = 0;
};

// Both cameras lost (one failed for good, the other silent past the start-up grace), then one
// delivers again: nothing can pair, so its frames are tracked alone.
TEST(CameraReopen, WithBothLostTheCameraThatDeliversAgainIsTrackedAlone) {
  std::vector<std::unique_ptr<drivers::Camera>> cameras;
  cameras.push_back(std::make_unique<LateCamera>(3s));  // beyond the 2 s first-frame grace
  cameras.push_back(std::make_unique<FlakyCamera>(1'000'000));
  TrackingPipeline pipeline(std::move(cameras), two_cameras(), tracker::TrackerConfig{},
                            PipelineOptions{});
  pipeline.start();
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (pipeline.snapshot().single_camera_sets < 10 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  const auto health = pipeline.camera_health();
  pipeline.stop();
  EXPECT_GE(pipeline.snapshot().single_camera_sets, 10u) << "cam0 was never tracked alone";
  EXPECT_EQ(pipeline.snapshot().cameras_in_set, 1);
  ASSERT_EQ(health.size(), 2u);
  EXPECT_NE(health[0].state, drivers::CameraState::lost);
  EXPECT_EQ(health[1].state, drivers::CameraState::lost);
}

}  // namespace
}  // namespace handgrid::daemon
