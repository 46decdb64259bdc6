// A USB 2 bus with two UVC cameras runs out of isochronous bandwidth, and the kernel says so with
// ENOSPC from VIDIOC_STREAMON. Neither vivid nor v4l2loopback has a bus to run out of, so this
// binary injects that one fault at the system-call boundary: it defines ioctl(), which the
// camera driver's calls bind to, and answers VIDIOC_STREAMON with ENOSPC while the negotiated
// format is one the test declares too big; every other call goes to the kernel unchanged. The
// camera back end above it is the real one, on a real vivid camera.
#include <linux/videodev2.h>
#include <sys/ioctl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdarg>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drivers/camera/v4l2/v4l2_camera.hpp"
#include "tests/vm/camera_log.hpp"
#include "tests/vm/v4l2_device.hpp"

namespace {

// Formats at least this wide and tall have "no bandwidth"; 0 turns the fault off.
std::atomic<unsigned> refused_width{0};
std::atomic<unsigned> refused_height{0};
std::atomic<int> refused_streamons{0};

long kernel_ioctl(int fd, unsigned long request, void* arg) {
  return ::syscall(SYS_ioctl, fd, request, arg);
}

bool format_is_refused(int fd) {
  if (refused_width.load() == 0) return false;
  v4l2_format format{};
  format.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (kernel_ioctl(fd, VIDIOC_G_FMT, &format) < 0) return false;
  return format.fmt.pix.width >= refused_width.load() &&
         format.fmt.pix.height >= refused_height.load();
}

}  // namespace

extern "C" int ioctl(int fd, unsigned long request, ...) noexcept {
  va_list args;
  va_start(args, request);
  void* arg = va_arg(args, void*);
  va_end(args);
  if (request == VIDIOC_STREAMON && format_is_refused(fd)) {
    ++refused_streamons;
    errno = ENOSPC;
    return -1;
  }
  return static_cast<int>(kernel_ioctl(fd, request, arg));
}

namespace handgrid::vm {
namespace {

using drivers::CameraFrame;
using drivers::CameraState;
using drivers::CaptureFormat;
using drivers::CaptureStatus;
using drivers::V4l2Camera;
using drivers::V4l2CameraConfig;
using namespace std::chrono_literals;

class UsbBandwidth : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto nodes = video_nodes_of_driver("vivid");
    ASSERT_FALSE(nodes.empty()) << "no vivid camera: did tests/vm/guest/devices.sh run?";
    config_.device = nodes[0];
    config_.mode = {CaptureFormat::yuyv, 640, 480, 30};
    config_.lock_controls = false;
    refused_streamons = 0;
  }
  void TearDown() override {
    refused_width = 0;
    refused_height = 0;
  }

  V4l2CameraConfig config_;
};

// 640x480 uncompressed does not fit on the bus, 640x360 does: the camera says why in words a
// field engineer can act on and streams the configured fallback.
TEST_F(UsbBandwidth, NoSpaceOnStreamonIsExplainedAndTheFallbackStreams) {
  refused_width = 640;
  refused_height = 480;
  config_.fallbacks = {{CaptureFormat::yuyv, 640, 360, 30}};
  CameraLogLines log;
  V4l2Camera camera(config_, log.sink());
  camera.start();
  ASSERT_EQ(camera.health().state, CameraState::streaming) << camera.health().detail;
  EXPECT_EQ(refused_streamons.load(), 1);
  ASSERT_TRUE(camera.streaming_mode().has_value());
  EXPECT_EQ(*camera.streaming_mode(), config_.fallbacks[0]);
  EXPECT_TRUE(log.contains("the USB bus has no bandwidth left for")) << log.lines.size();
  EXPECT_TRUE(log.contains("put them on different buses")) << log.lines.size();

  CameraFrame frame;
  ASSERT_EQ(camera.next(frame, 5000ms), CaptureStatus::frame) << camera.health().detail;
  EXPECT_EQ(frame.image.cols, 640);
  EXPECT_EQ(frame.image.rows, 360);
  camera.stop();
}

// With no mode that fits, the camera does not stream and its health names the bandwidth as the
// reason, so the console and the health state show it.
TEST_F(UsbBandwidth, WithoutAFittingModeTheCameraIsNotStreamingAndSaysWhy) {
  refused_width = 1;
  refused_height = 1;
  config_.fallbacks = {{CaptureFormat::yuyv, 640, 360, 30}};
  CameraLogLines log;
  V4l2Camera camera(config_, log.sink());
  camera.start();
  EXPECT_NE(camera.health().state, CameraState::streaming);
  EXPECT_EQ(refused_streamons.load(), 2);
  EXPECT_NE(camera.health().detail.find("no bandwidth left"), std::string::npos)
      << camera.health().detail;
}

}  // namespace
}  // namespace handgrid::vm
