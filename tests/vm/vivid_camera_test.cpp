// The V4L2 camera back end on vivid, the kernel's virtual camera: two cameras in YUYV paired by
// capture time, format fallback, control locking, and an unplug (vivid's Disconnect control,
// then reloading the driver) that the camera recovers from through start().
#include <fcntl.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <thread>
#include <vector>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "drivers/camera/frame_pairer.hpp"
#include "drivers/camera/v4l2/v4l2_camera.hpp"
#include "drivers/camera/v4l2/v4l2_device.hpp"
#include "drivers/camera/v4l2/v4l2_listing.hpp"
#include "tests/vm/camera_log.hpp"
#include "tests/vm/v4l2_device.hpp"

namespace handgrid::vm {
namespace {

using drivers::CameraFrame;
using drivers::CameraState;
using drivers::CaptureFormat;
using drivers::CaptureStatus;
using drivers::V4l2Camera;
using drivers::V4l2CameraConfig;
using namespace std::chrono_literals;

constexpr auto kFrameTimeout = 5000ms;

std::int64_t monotonic_now_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1000000LL + ts.tv_nsec / 1000;
}

V4l2CameraConfig vivid_config(const std::string& node) {
  V4l2CameraConfig config;
  config.device = node;
  config.mode = {CaptureFormat::yuyv, 640, 480, 30};
  config.lock_controls = false;
  return config;
}

// vivid's 75% colour bars: white at the left, black at the right of the middle row.
void expect_colour_bars(const cv::Mat& bgr) {
  ASSERT_EQ(bgr.type(), CV_8UC3);
  const cv::Vec3b left = bgr.at<cv::Vec3b>(bgr.rows / 2, 8);
  const cv::Vec3b right = bgr.at<cv::Vec3b>(bgr.rows / 2, bgr.cols - 8);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(left[c], 191, 12) << "channel " << c;
    EXPECT_NEAR(right[c], 0, 12) << "channel " << c;
  }
}

std::string times_of(const std::vector<CameraFrame>& frames) {
  std::string text;
  for (const auto& f : frames) text += " " + std::to_string(f.t_us);
  return text;
}

TEST(VividCamera, TwoCamerasInYuyvDeliverBgrFramesThatPairByCaptureTime) {
  const auto nodes = video_nodes_of_driver("vivid");
  ASSERT_EQ(nodes.size(), 2u);
  ASSERT_EQ(drivers::capture_nodes().size(), 2u) << "vivid's two cameras are the capture nodes";
  const std::string listing = drivers::describe_capture_node(nodes[0]);
  EXPECT_NE(listing.find("YUYV"), std::string::npos) << listing;
  EXPECT_NE(listing.find("640x480"), std::string::npos) << listing;
  EXPECT_NE(listing.find("Gain"), std::string::npos) << listing;
  // vivid offers raw formats only: Motion-JPEG is tested through v4l2loopback.
  EXPECT_EQ(listing.find("MJPG"), std::string::npos) << listing;

  // 320x180, vivid's smallest webcam size: a loaded emulated guest keeps its pace best.
  V4l2CameraConfig config0 = vivid_config(nodes[0]), config1 = vivid_config(nodes[1]);
  config0.mode = config1.mode = {CaptureFormat::yuyv, 320, 180, 30};
  V4l2Camera cam0(config0), cam1(config1);
  cam0.start();
  cam1.start();
  ASSERT_EQ(cam0.health().state, CameraState::streaming) << cam0.health().detail;
  ASSERT_EQ(cam1.health().state, CameraState::streaming) << cam1.health().detail;

  // Each camera captured in its own thread, as the daemon does.
  std::vector<CameraFrame> frames[2];
  auto capture = [&](V4l2Camera& camera, std::vector<CameraFrame>& out) {
    for (int n = 0; n < 40; ++n) {
      CameraFrame frame;
      if (camera.next(frame, kFrameTimeout) != CaptureStatus::frame) return;
      out.push_back(std::move(frame));
    }
  };
  std::thread t0(capture, std::ref(cam0), std::ref(frames[0]));
  std::thread t1(capture, std::ref(cam1), std::ref(frames[1]));
  t0.join();
  t1.join();
  ASSERT_EQ(frames[0].size(), 40u);
  ASSERT_EQ(frames[1].size(), 40u);
  for (const auto& side : frames) {
    expect_colour_bars(side.back().image);
    for (std::size_t i = 1; i < side.size(); ++i) {
      EXPECT_GT(side[i].t_us, side[i - 1].t_us);
      EXPECT_GT(side[i].sequence, side[i - 1].sequence);
    }
    // vivid stamps a frame's ideal time, which drifts from delivery by seconds when two cameras
    // load a slow emulated guest; CLOCK_REALTIME would be decades away.
    EXPECT_NEAR(side.back().t_us, monotonic_now_us(), 10'000'000);
  }

  // Two streams at one rate always have a frame within half a period of each other.
  const std::int64_t period_us =
      (frames[0].back().t_us - frames[0].front().t_us) / (frames[0].size() - 1);
  drivers::FramePairer pairer(period_us / 2 + 1, 4);
  std::size_t next[2] = {0, 0};
  std::vector<drivers::FramePair> pairs;
  while (next[0] < frames[0].size() || next[1] < frames[1].size()) {
    const bool take0 =
        next[1] >= frames[1].size() ||
        (next[0] < frames[0].size() && frames[0][next[0]].t_us <= frames[1][next[1]].t_us);
    const std::size_t camera = take0 ? 0 : 1;
    pairer.push(camera, frames[camera][next[camera]++]);
    while (auto pair = pairer.pop()) pairs.push_back(std::move(*pair));
  }
  // A loaded emulated guest delays vivid's frames irregularly, so not every frame finds a
  // partner; those that pair are within tolerance, and every frame is accounted for.
  const auto& counted = pairer.counters();
  EXPECT_GE(pairs.size(), 5u) << "unpaired " << counted.unpaired_dropped
                              << "\ncam0:" << times_of(frames[0])
                              << "\ncam1:" << times_of(frames[1]);
  EXPECT_EQ(2 * counted.pairs + counted.unpaired_dropped + counted.overflow_dropped +
                pairer.pending(0) + pairer.pending(1),
            80u);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    EXPECT_LE(std::abs(pairs[i].frames[0].t_us - pairs[i].frames[1].t_us), period_us / 2 + 1);
    if (i > 0) {
      EXPECT_GT(pairs[i].t_us, pairs[i - 1].t_us);
    }
  }
  EXPECT_EQ(cam0.health().frames, 40u);
}

// vivid's webcam input has 320x180, 640x360, 640x480 and larger sizes, and no Motion-JPEG.
TEST(VividCamera, FallsBackToAnOfferedModeDeliversScaledI420AndLocksGain) {
  const auto nodes = video_nodes_of_driver("vivid");
  ASSERT_FALSE(nodes.empty());
  {
    drivers::V4l2Device setup(nodes[0]);
    setup.set_control(V4L2_CID_AUTOGAIN, 1);
  }
  V4l2CameraConfig config = vivid_config(nodes[0]);
  config.mode = {CaptureFormat::mjpeg, 640, 480, 30};
  config.fallbacks = {{CaptureFormat::yuyv, 320, 240, 30}, {CaptureFormat::yuyv, 640, 360, 30}};
  config.output = drivers::PixelFormat::yuv420;
  config.scale_denom = 2;
  config.lock_controls = true;
  config.settle = 300ms;
  CameraLogLines log;
  V4l2Camera camera(config, log.sink());
  camera.start();
  ASSERT_EQ(camera.health().state, CameraState::streaming) << camera.health().detail;
  EXPECT_EQ(*camera.streaming_mode(), config.fallbacks[1]);
  EXPECT_TRUE(log.contains("does not offer MJPG")) << log.lines.front();
  EXPECT_TRUE(log.contains("offers YUYV 320x180 instead")) << log.lines[1];

  CameraFrame frame;
  ASSERT_EQ(camera.next(frame, kFrameTimeout), CaptureStatus::frame) << camera.health().detail;
  EXPECT_EQ(frame.format, drivers::PixelFormat::yuv420);
  ASSERT_EQ(frame.image.type(), CV_8UC1);
  ASSERT_EQ(frame.image.size(), cv::Size(320, 180 * 3 / 2));
  cv::Mat bgr;
  cv::cvtColor(frame.image, bgr, cv::COLOR_YUV2BGR_I420);
  expect_colour_bars(bgr);

  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (!log.contains("locked gain") && std::chrono::steady_clock::now() < deadline) {
    ASSERT_EQ(camera.next(frame, kFrameTimeout), CaptureStatus::frame);
  }
  ASSERT_TRUE(log.contains("locked gain at ")) << log.lines.back();
  drivers::V4l2Device observer(nodes[0]);
  EXPECT_EQ(observer.control(V4L2_CID_AUTOGAIN), 0);
}

// What `handgrid cams` prints about the two vivid cameras.
TEST(VividCamera, HandgridCamsListsBothCamerasWithFormatsAndControls) {
  std::string output;
  FILE* pipe = ::popen(HANDGRID_TOOL " cams", "r");
  ASSERT_NE(pipe, nullptr);
  char chunk[4096];
  while (std::size_t n = std::fread(chunk, 1, sizeof chunk, pipe)) output.append(chunk, n);
  ASSERT_EQ(::pclose(pipe), 0) << output;
  for (const auto& node : video_nodes_of_driver("vivid")) {
    EXPECT_NE(output.find(node + "\n  card vivid"), std::string::npos) << node << "\n" << output;
  }
  EXPECT_NE(output.find("YUYV (YUYV 4:2:2)"), std::string::npos) << output;
  EXPECT_NE(output.find("640x480 @"), std::string::npos) << output;
  EXPECT_NE(output.find("Gain (int)"), std::string::npos) << output;
}

std::uint32_t control_id_named(const std::string& node, const std::string& name) {
  drivers::V4l2Device device(node);
  for (const auto& control : device.controls()) {
    if (control.name == name) return control.id;
  }
  return 0;
}

int run(const char* command) { return std::system(command); }

CaptureStatus next_status_change(V4l2Camera& camera, CameraFrame& frame) {
  auto status = CaptureStatus::frame;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (status == CaptureStatus::frame && std::chrono::steady_clock::now() < deadline) {
    status = camera.next(frame, kFrameTimeout);
  }
  return status;
}

// Keeps calling start() with a doubling back-off, as the daemon's capture thread does.
void reopen_until_streaming(V4l2Camera& camera) {
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  auto backoff = 50ms;
  while (camera.health().state != CameraState::streaming &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(backoff);
    backoff = std::min(backoff * 2, std::chrono::milliseconds(1000));
    camera.start();
  }
}

// vivid's Disconnect control fails the stream with ENODEV and unregisters the node until its
// last user closes it, as an unplugged camera; unloading the driver then takes the node away
// altogether, and loading it again is the camera plugged back in.
TEST(VividCamera, AnUnplugMakesTheCameraLostAndStartRecoversItOnceTheDeviceIsBack) {
  const auto nodes = video_nodes_of_driver("vivid");
  ASSERT_FALSE(nodes.empty());
  const std::uint32_t disconnect = control_id_named(nodes[0], "Disconnect");
  ASSERT_NE(disconnect, 0u) << "vivid has no Disconnect control";
  CameraLogLines log;
  V4l2Camera camera(vivid_config(nodes[0]), log.sink());
  camera.start();
  CameraFrame frame;
  ASSERT_EQ(camera.next(frame, kFrameTimeout), CaptureStatus::frame) << camera.health().detail;
  {
    drivers::V4l2Device control(nodes[0]);
    control.set_control(disconnect, 1);
  }
  ASSERT_EQ(next_status_change(camera, frame), CaptureStatus::lost);
  EXPECT_EQ(camera.health().state, CameraState::lost);
  EXPECT_NE(camera.health().detail.find("No such device"), std::string::npos)
      << camera.health().detail;
  EXPECT_EQ(camera.next(frame, kFrameTimeout), CaptureStatus::lost);

  // The camera closed the node when it was lost, so the driver can go.
  ASSERT_EQ(run("modprobe -r vivid"), 0) << "the lost camera still holds the device";
  camera.start();
  EXPECT_EQ(camera.health().state, CameraState::reopening);
  EXPECT_NE(camera.health().detail.find("cannot open"), std::string::npos)
      << camera.health().detail;

  ASSERT_EQ(run("modprobe vivid n_devs=2 node_types=0x1,0x1"), 0);
  reopen_until_streaming(camera);
  ASSERT_EQ(camera.health().state, CameraState::streaming) << camera.health().detail;
  EXPECT_GE(camera.health().reopen_attempts, 2u);
  ASSERT_EQ(camera.next(frame, kFrameTimeout), CaptureStatus::frame);
  expect_colour_bars(frame.image);
}

}  // namespace
}  // namespace handgrid::vm
