// Live intrinsic capture through the Camera interface, fed by a simulated camera that shows the
// rendered board held still at one pose after another: views are kept once the board is still,
// repeats and moving boards are not, and the capture ends at the target, the source's end or
// the deadline.
#include "daemon/console/calibrate_capture.hpp"
#include "simulator/render/calibration_views.hpp"
#include "simulator/render/camera_rig.hpp"
#include "tests/test_time_scale.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <thread>
#include <vector>

namespace handgrid::daemon {
namespace {

// Plays a fixed list of frames, then reports the end of its recording.
class ScriptedCamera : public drivers::Camera {
 public:
  explicit ScriptedCamera(std::vector<cv::Mat> frames) : frames_(std::move(frames)) {}
  std::string name() const override { return "scripted"; }
  void start() override {}
  void stop() override {}
  drivers::CaptureStatus next(drivers::CameraFrame& out, std::chrono::milliseconds) override {
    if (position_ == frames_.size()) return drivers::CaptureStatus::finished;
    out.image = frames_[position_];
    out.format = drivers::PixelFormat::bgr24;
    out.sequence = static_cast<std::int64_t>(position_++);
    return drivers::CaptureStatus::frame;
  }
  std::size_t delivered() const { return position_; }

 private:
  std::vector<cv::Mat> frames_;
  std::size_t position_ = 0;
};

// Connected but silent: every wait times out.
class SilentCamera : public drivers::Camera {
 public:
  std::string name() const override { return "silent"; }
  void start() override {}
  void stop() override {}
  drivers::CaptureStatus next(drivers::CameraFrame&, std::chrono::milliseconds timeout) override {
    std::this_thread::sleep_for(timeout);
    return drivers::CaptureStatus::timeout;
  }
};

const calibration::BoardSpec kBoard{9, 6, 0.025};

std::vector<cv::Mat> rendered_views(int count) {
  const RigCalibration rig = sim::make_rig({});
  const sim::CalibrationViewRenderer renderer(
      RigCalibration{rig.image_width, rig.image_height, {rig.cameras[0]}}, sim::WorkbenchLayout{},
      sim::RenderOptions{}, 1);
  sim::AirPoseOptions options;
  options.count = count;
  options.seed = 21;
  // Held near, as an integrator does for the lens: the live search finds these at half size.
  options.near_m = 0.35;
  options.far_m = 0.55;
  const sim::ChessboardTarget target;
  std::vector<cv::Mat> views;
  for (const sim::BoardPose& pose :
       sim::air_board_poses(rig.cameras[0], {rig.image_width, rig.image_height}, target, options)) {
    views.push_back(renderer.render(0, target, pose, static_cast<std::int64_t>(views.size())));
  }
  return views;
}

std::optional<LiveCaptureEnd> run_to_end(LiveIntrinsicCapture& capture) {
  for (int i = 0; i < 10000; ++i) {
    if (const auto end = capture.step(std::chrono::milliseconds(50))) return end;
  }
  return std::nullopt;
}

TEST(CalibrationLiveCapture, KeepsStillDistinctViewsAndStopsAtTheTarget) {
  const std::vector<cv::Mat> views = rendered_views(6);
  const cv::Mat empty(views[0].size(), CV_8UC3, cv::Scalar(128, 128, 128));
  std::vector<cv::Mat> frames;
  for (const cv::Mat& view : views) {
    for (int i = 0; i < 10; ++i) frames.push_back(view);  // held still: offered twice
    frames.push_back(empty);                              // the board moved away
  }
  ScriptedCamera camera(frames);
  LiveCaptureOptions options;
  options.target_views = 4;
  options.require_coverage = false;
  options.timeout = test::scaled(options.timeout);  // 3 min; under the emulator the test took 100 s
  LiveIntrinsicCapture capture(camera, kBoard, options);
  EXPECT_EQ(run_to_end(capture), LiveCaptureEnd::enough_views);
  EXPECT_EQ(capture.kept_views(), 4);
  // Ended at the fourth still frame of a pose (11 frames each), before the last pose.
  EXPECT_EQ(camera.delivered() % 11, 4u);
  EXPECT_LT(camera.delivered(), frames.size());
  EXPECT_NE(capture.progress_text().find("views kept 4/4"), std::string::npos)
      << capture.progress_text();
}

// The daemon's cameras shrink frames for the tracker until the capture's request for full size
// takes effect: a first half-size frame must not fix the calibration's image size.
TEST(CalibrationLiveCapture, AShrunkFirstFrameDoesNotSetTheImageSize) {
  const std::vector<cv::Mat> views = rendered_views(6);
  const cv::Mat empty(views[0].size(), CV_8UC3, cv::Scalar(128, 128, 128));
  cv::Mat shrunk;
  cv::resize(views[0], shrunk, {}, 0.5, 0.5, cv::INTER_AREA);
  std::vector<cv::Mat> frames{shrunk};
  for (const cv::Mat& view : views) {
    for (int i = 0; i < 10; ++i) frames.push_back(view);
    frames.push_back(empty);
  }
  ScriptedCamera camera(frames);
  LiveCaptureOptions options;
  options.target_views = 4;
  options.require_coverage = false;
  options.timeout = test::scaled(options.timeout);  // 3 min; under the emulator the test took 100 s
  LiveIntrinsicCapture capture(camera, kBoard, options);
  EXPECT_EQ(run_to_end(capture), LiveCaptureEnd::enough_views);
  EXPECT_EQ(capture.kept_views(), 4);
  ASSERT_NE(capture.session(), nullptr);
  EXPECT_EQ(capture.session()->image_size(), views[0].size());
}

TEST(CalibrationLiveCapture, AMovingBoardIsNeverTaken) {
  const cv::Mat view = rendered_views(1).front();
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 20; ++i) {
    // Two pixels a frame to the right: 60 px/s at 30 fps, a board carried, not held.
    const cv::Matx23d shift(1, 0, 2.0 * i, 0, 1, 0);
    cv::Mat moved;
    cv::warpAffine(view, moved, shift, view.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    frames.push_back(moved);
  }
  ScriptedCamera camera(frames);
  LiveIntrinsicCapture capture(camera, kBoard, {});
  EXPECT_EQ(run_to_end(capture), LiveCaptureEnd::camera_finished);
  EXPECT_EQ(capture.kept_views(), 0);
  EXPECT_EQ(capture.frames(), 20);
}

TEST(CalibrationLiveCapture, TheDeadlineEndsASilentCamera) {
  SilentCamera camera;
  LiveCaptureOptions options;
  options.timeout = std::chrono::milliseconds(200);
  LiveIntrinsicCapture capture(camera, kBoard, options);
  EXPECT_EQ(run_to_end(capture), LiveCaptureEnd::timed_out);
  EXPECT_EQ(capture.session(), nullptr);
}

}  // namespace
}  // namespace handgrid::daemon
