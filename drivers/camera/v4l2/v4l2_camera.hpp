// The V4L2 camera back end: a UVC camera (or vivid, v4l2loopback) streamed through mmap buffers,
// with format fallback when the USB bus is full, automatic controls locked after a settle
// period, and loss detection (unplug, I/O error, stalled stream) that start() recovers from.
#pragma once

#include "drivers/camera/camera.hpp"
#include "drivers/camera/mjpeg/mjpeg_decoder.hpp"
#include "drivers/camera/v4l2/capture_mode.hpp"
#include "drivers/camera/v4l2/v4l2_device.hpp"

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace handgrid::drivers {

struct V4l2CameraConfig {
  // A stable name: /dev/v4l/by-id/..., /dev/v4l/by-path/... or a udev name such as
  // /dev/handgrid-cam0; resolved again at every (re)open, so a replugged camera is found.
  std::filesystem::path device;
  CaptureMode mode;
  // Tried in order when `mode` cannot stream (no USB bandwidth) or is not offered.
  std::vector<CaptureMode> fallbacks;
  PixelFormat output = PixelFormat::bgr24;
  // Deliver what costs least instead of `output`: YUYV frames as captured, MJPEG frames decoded
  // straight into I420 at the scale request_scale() asked for (scale_denom until then).
  bool native = false;
  // Frames are delivered at 1/scale_denom of the captured size (1, 2, 4 or 8); MJPEG frames
  // shrink while they are decoded.
  int scale_denom = 1;
  unsigned buffers = 4;
  bool lock_controls = true;
  std::chrono::milliseconds settle{3000};         // from streaming to locking the controls
  std::chrono::milliseconds stall_timeout{2000};  // no frame for this long: the camera is lost
};

// The configuration's problem in words, or empty when the back end can run it.
std::string v4l2_config_problem(const V4l2CameraConfig& config);

using CameraLog = std::function<void(const std::string& line)>;

class V4l2Camera : public Camera {
 public:
  // `log` gets one line per event (mode chosen, fallback, controls locked, lost); standard error
  // when empty. Throws std::invalid_argument on a configuration v4l2_config_problem rejects.
  V4l2Camera(V4l2CameraConfig config, CameraLog log = {});
  ~V4l2Camera() override;

  std::string name() const override { return config_.device.string(); }
  // Opens and starts streaming; on failure the camera is lost (see health()) and next() says
  // so, and a later start() tries again.
  void start() override;
  void stop() override;
  CaptureStatus next(CameraFrame& out, std::chrono::milliseconds timeout) override;
  CameraHealth health() const override;
  void request_scale(int scale_denom) override;
  // The mode streaming now, or nothing.
  std::optional<CaptureMode> streaming_mode() const;

 private:
  bool try_mode(const CaptureMode& mode, std::string& why_not);
  void convert(const DequeuedBuffer& buffer, CameraFrame& out);
  // The capture time of a frame on CLOCK_MONOTONIC, microseconds.
  std::int64_t frame_time_us(const DequeuedBuffer& buffer);
  void mark_lost(const std::string& reason);
  void set_state(CameraState state, const std::string& detail);
  void say(const std::string& line) const;

  V4l2CameraConfig config_;
  CameraLog log_;
  std::unique_ptr<V4l2Device> device_;
  MjpegDecoder decoder_;
  cv::Mat scratch_;
  int native_scale_denom_;  // native MJPEG decoding's scale, from request_scale()
  std::optional<CaptureMode> streaming_mode_;
  v4l2_pix_format pix_{};
  std::chrono::steady_clock::time_point streaming_since_, last_frame_at_;
  bool controls_locked_ = false;
  bool warned_timestamps_ = false;
  bool ever_started_ = false;
  std::int64_t last_sequence_ = -1;

  mutable std::mutex health_mutex_;
  CameraHealth health_;
};

}  // namespace handgrid::drivers
