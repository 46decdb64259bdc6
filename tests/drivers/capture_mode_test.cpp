// Capture modes as the configuration writes them.
#include "drivers/camera/v4l2/capture_mode.hpp"
#include "drivers/camera/v4l2/v4l2_camera.hpp"

#include <gtest/gtest.h>

namespace handgrid::drivers {
namespace {

TEST(CaptureMode, ReadsFormatSizeAndRate) {
  const auto mode = parse_capture_mode(" MJPEG 1280x720@15 ");
  ASSERT_TRUE(mode);
  EXPECT_EQ(*mode, (CaptureMode{CaptureFormat::mjpeg, 1280, 720, 15}));
  EXPECT_EQ(capture_mode_text(*mode), "mjpeg 1280x720@15");
  EXPECT_EQ(parse_capture_mode("yuyv 320x240@7.5")->fps, 7.5);
}

TEST(CaptureMode, RejectsWhatACameraCannotMean) {
  for (const char* text : {"", "yuyv", "h264 640x480@30", "yuyv 640x480", "yuyv 640x480@30fps",
                           "yuyv 641x480@30", "yuyv 640x480@0", "mjpeg 0x0@30"}) {
    EXPECT_FALSE(parse_capture_mode(text)) << text;
  }
}

TEST(CaptureMode, ReadsACommaSeparatedFallbackList) {
  const auto modes = parse_capture_modes("mjpeg 640x480@30, yuyv 320x240@30");
  ASSERT_TRUE(modes);
  ASSERT_EQ(modes->size(), 2u);
  EXPECT_EQ((*modes)[1], (CaptureMode{CaptureFormat::yuyv, 320, 240, 30}));
  EXPECT_TRUE(parse_capture_modes("")->empty());
  EXPECT_FALSE(parse_capture_modes("mjpeg 640x480@30,"));
}

TEST(V4l2CameraConfig, RejectsOutputsTheCaptureCannotGive) {
  V4l2CameraConfig config;
  config.device = "/dev/handgrid-cam0";
  EXPECT_EQ(v4l2_config_problem(config), "");
  config.fallbacks = {{CaptureFormat::mjpeg, 640, 480, 30}};
  config.output = PixelFormat::yuyv;
  EXPECT_NE(v4l2_config_problem(config), "");
  config.output = PixelFormat::bgr24;
  config.scale_denom = 3;
  EXPECT_NE(v4l2_config_problem(config), "");
  config.scale_denom = 1;
  config.device.clear();
  EXPECT_NE(v4l2_config_problem(config), "");
}

TEST(V4l2Camera, AMissingDeviceIsLostWithTheReasonAndNextSaysSo) {
  V4l2CameraConfig config;
  config.device = "/dev/handgrid-no-such-camera";
  std::vector<std::string> lines;
  V4l2Camera camera(config, [&](const std::string& line) { lines.push_back(line); });
  camera.start();
  const CameraHealth health = camera.health();
  EXPECT_EQ(health.state, CameraState::lost);
  EXPECT_NE(health.detail.find("/dev/handgrid-no-such-camera"), std::string::npos);
  CameraFrame frame;
  EXPECT_EQ(camera.next(frame, std::chrono::milliseconds(10)), CaptureStatus::lost);
  camera.start();
  EXPECT_EQ(camera.health().state, CameraState::reopening);
  EXPECT_EQ(camera.health().reopen_attempts, 1u);
}

}  // namespace
}  // namespace handgrid::drivers
