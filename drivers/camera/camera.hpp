// The one interface every camera back end (V4L2, libcamera, replay) implements.
#pragma once

#include <opencv2/core.hpp>

#include <chrono>
#include <cstdint>
#include <string>

namespace handgrid::drivers {

enum class PixelFormat { bgr24, yuyv, yuv420 };

struct CameraFrame {
  cv::Mat image;  // pixels in `format`; BGR24 is CV_8UC3
  PixelFormat format = PixelFormat::bgr24;
  std::int64_t t_us = 0;      // capture time on the monotonic clock of this camera's source
  std::int64_t sequence = 0;  // frame counter of the source; gaps mean the source dropped frames
};

enum class CaptureStatus {
  frame,     // `out` holds a new frame
  timeout,   // nothing within the timeout; the camera is still open
  finished,  // a finite source has no more frames
  lost,      // the device failed or vanished; reopen with start()
};

class Camera {
 public:
  virtual ~Camera() = default;
  // Human-readable identity for logs and the console, e.g. "replay:cam0" or "/dev/handgrid-cam0".
  virtual std::string name() const = 0;
  virtual void start() = 0;
  virtual void stop() = 0;
  // Blocks up to `timeout` for the next frame. May reuse `out.image`'s buffer.
  virtual CaptureStatus next(CameraFrame& out, std::chrono::milliseconds timeout) = 0;
  // A live camera's frames are worth less the older they get, so a slow consumer drops them; a
  // source that only runs when asked (a replay at full speed) must be waited for instead.
  virtual bool is_live() const { return true; }
};

}  // namespace handgrid::drivers
