// The optional libcamera back end (-DHANDGRID_LIBCAMERA=ON): for boards whose cameras libcamera
// drives (CSI cameras, or UVC through its uvcvideo pipeline). Kept small and apart because the
// libcamera API moves between releases (Debian 12 has 0.0.3).
#pragma once

#include "drivers/camera/camera.hpp"
#include "drivers/camera/v4l2/capture_mode.hpp"

#include <memory>
#include <string>

namespace handgrid::drivers {

struct LibcameraCameraConfig {
  std::string id;  // libcamera's camera id; empty: the index-th camera the manager lists
  std::size_t index = 0;
  CaptureMode mode;  // YUYV or MJPEG, size; the rate is the pipeline's
  unsigned buffers = 4;
};

class LibcameraCamera : public Camera {
 public:
  explicit LibcameraCamera(LibcameraCameraConfig config);
  ~LibcameraCamera() override;

  std::string name() const override;
  // Acquires and starts the camera; on failure the camera is lost (health() says why).
  void start() override;
  void stop() override;
  CaptureStatus next(CameraFrame& out, std::chrono::milliseconds timeout) override;
  CameraHealth health() const override;

 private:
  struct Session;
  LibcameraCameraConfig config_;
  std::unique_ptr<Session> session_;
  CameraHealth stopped_health_;
};

}  // namespace handgrid::drivers
