// The libcamera back end against the real libcamera, on a machine without a camera it drives:
// its camera manager starts, no camera matches, and the camera says which it looked for and what
// libcamera found, then recovers the same way when asked again.
#include "drivers/camera/libcamera/libcamera_camera.hpp"

#include <gtest/gtest.h>

namespace handgrid::drivers {
namespace {

TEST(LibcameraCamera, ACameraLibcameraDoesNotHaveIsLostWithItsIdAndWhatWasFound) {
  LibcameraCameraConfig config;
  config.id = "/base/handgrid/no-such-camera";
  LibcameraCamera camera(config);
  EXPECT_EQ(camera.name(), "libcamera:/base/handgrid/no-such-camera");
  EXPECT_EQ(camera.health().state, CameraState::stopped);
  camera.start();
  const CameraHealth health = camera.health();
  EXPECT_EQ(health.state, CameraState::lost);
  EXPECT_NE(health.detail.find("libcamera:/base/handgrid/no-such-camera"), std::string::npos)
      << health.detail;
  EXPECT_NE(health.detail.find("libcamera has no such camera; it found "), std::string::npos)
      << health.detail;
  CameraFrame frame;
  EXPECT_EQ(camera.next(frame, std::chrono::milliseconds(10)), CaptureStatus::lost);
  // A second attempt is a reopen: counted, and the camera manager is started again.
  camera.start();
  EXPECT_EQ(camera.health().state, CameraState::lost);
  EXPECT_EQ(camera.health().reopen_attempts, 1u);
  camera.stop();
  EXPECT_EQ(camera.health().state, CameraState::stopped);
}

TEST(LibcameraCamera, AnIndexPastTheCamerasFoundIsLost) {
  LibcameraCameraConfig config;
  config.index = 64;  // no machine has 65 cameras libcamera drives
  LibcameraCamera camera(config);
  EXPECT_EQ(camera.name(), "libcamera:64");
  camera.start();
  EXPECT_EQ(camera.health().state, CameraState::lost);
  EXPECT_NE(camera.health().detail.find("libcamera:64: libcamera has no such camera"),
            std::string::npos)
      << camera.health().detail;
}

}  // namespace
}  // namespace handgrid::drivers
