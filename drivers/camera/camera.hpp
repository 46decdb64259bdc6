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

// What the daemon reports per camera; back ends that cannot fail leave it `unknown`.
enum class CameraState { unknown, stopped, streaming, lost, reopening };

struct CameraHealth {
  CameraState state = CameraState::unknown;
  std::uint64_t frames = 0;           // delivered since construction
  std::uint64_t dropped = 0;          // lost by the source (sequence gaps) or corrupt
  std::uint64_t reopen_attempts = 0;  // start() calls after the camera was lost
  std::string detail;                 // the mode streaming, or why the camera was lost
};

const char* camera_state_name(CameraState state);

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
  // Asks for frames shrunk by scale_denom (1, 2, 4 or 8) where the back end can shrink without
  // a full-size decode (MJPEG in the DCT domain); the others keep delivering what they capture,
  // so a consumer goes by each frame's size. Call from the thread that calls next(); it takes
  // effect from the next frame.
  virtual void request_scale(int /*scale_denom*/) {}
  // Safe to call from any thread while another one calls next().
  virtual CameraHealth health() const { return {}; }
};

}  // namespace handgrid::drivers
