// Streaming, fallback, control locking and loss detection of one V4L2 camera.
#include "drivers/camera/v4l2/v4l2_camera.hpp"

#include "drivers/camera/v4l2/control_lock.hpp"

#include <opencv2/imgproc.hpp>

#include <poll.h>
#include <time.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <iostream>
#include <sstream>

namespace handgrid::drivers {
namespace {

std::int64_t monotonic_now_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000 + ts.tv_nsec / 1000;
}

std::string no_bandwidth_explanation(const std::string& device, const CaptureMode& mode) {
  return device + ": the USB bus has no bandwidth left for " + capture_mode_text(mode) +
         " (VIDIOC_STREAMON: No space left on device). Two cameras on one USB 2 bus cannot "
         "both stream uncompressed 640x480; put them on different buses, or configure MJPEG, "
         "a smaller size or a lower rate";
}

}  // namespace

std::string v4l2_config_problem(const V4l2CameraConfig& config) {
  if (config.device.empty()) return "no device path";
  if (config.scale_denom != 1 && config.scale_denom != 2 && config.scale_denom != 4 &&
      config.scale_denom != 8) {
    return "scale must be 1, 2, 4 or 8";
  }
  if (config.buffers < 2 || config.buffers > 32) return "buffers must be 2 to 32";
  if (config.stall_timeout.count() <= 0) return "the stall timeout must be positive";
  std::vector<CaptureMode> modes = config.fallbacks;
  modes.push_back(config.mode);
  for (const CaptureMode& mode : modes) {
    if (config.native) break;
    if (mode.format == CaptureFormat::mjpeg && config.output == PixelFormat::yuyv) {
      return capture_mode_text(mode) + " cannot be delivered as YUYV (use bgr24 or yuv420)";
    }
    if (mode.format == CaptureFormat::yuyv && config.output == PixelFormat::yuyv &&
        config.scale_denom != 1) {
      return "YUYV output is delivered at the captured size only (scale 1)";
    }
  }
  return "";
}

V4l2Camera::V4l2Camera(V4l2CameraConfig config, CameraLog log)
    : config_(std::move(config)), log_(std::move(log)), native_scale_denom_(config_.scale_denom) {
  if (const auto problem = v4l2_config_problem(config_); !problem.empty()) {
    throw std::invalid_argument("V4L2 camera " + config_.device.string() + ": " + problem);
  }
  health_.state = CameraState::stopped;
}

V4l2Camera::~V4l2Camera() = default;

void V4l2Camera::say(const std::string& line) const {
  if (log_) {
    log_(line);
  } else {
    std::cerr << "camera " << name() << ": " << line << std::endl;
  }
}

void V4l2Camera::set_state(CameraState state, const std::string& detail) {
  std::lock_guard lock(health_mutex_);
  health_.state = state;
  health_.detail = detail;
}

CameraHealth V4l2Camera::health() const {
  std::lock_guard lock(health_mutex_);
  return health_;
}

std::optional<CaptureMode> V4l2Camera::streaming_mode() const { return streaming_mode_; }

void V4l2Camera::request_scale(int scale_denom) {
  if (scale_denom == 1 || scale_denom == 2 || scale_denom == 4 || scale_denom == 8) {
    native_scale_denom_ = scale_denom;
  }
}

bool V4l2Camera::try_mode(const CaptureMode& mode, std::string& why_not) {
  const std::uint32_t fourcc = fourcc_of(mode.format);
  bool offered = false;
  for (const auto& format : device_->formats()) offered |= format.fourcc == fourcc;
  if (!offered) {
    why_not = capture_mode_text(mode) + ": the camera does not offer " + fourcc_text(fourcc);
    return false;
  }
  pix_ = device_->set_format(fourcc, static_cast<std::uint32_t>(mode.width),
                             static_cast<std::uint32_t>(mode.height));
  if (pix_.pixelformat != fourcc || pix_.width != static_cast<std::uint32_t>(mode.width) ||
      pix_.height != static_cast<std::uint32_t>(mode.height)) {
    // The calibration holds for one size only, so a near miss is no match.
    why_not = capture_mode_text(mode) + ": the camera offers " + fourcc_text(pix_.pixelformat) +
              " " + std::to_string(pix_.width) + "x" + std::to_string(pix_.height) + " instead";
    return false;
  }
  const double fps = device_->set_frame_rate(mode.fps);
  if (fps > 0 && std::abs(fps - mode.fps) > 0.5) {
    std::ostringstream text;
    text << capture_mode_text(mode) << ": the camera runs at " << fps << " fps instead";
    say(text.str());
  }
  try {
    device_->start_streaming(config_.buffers);
  } catch (const V4l2Error& e) {
    if (e.error_number() != ENOSPC) throw;
    why_not = no_bandwidth_explanation(name(), mode);
    return false;
  }
  return true;
}

void V4l2Camera::start() {
  if (device_ && device_->streaming()) return;
  {
    std::lock_guard lock(health_mutex_);
    if (ever_started_) ++health_.reopen_attempts;
  }
  const bool reopening = ever_started_;
  ever_started_ = true;
  std::vector<CaptureMode> modes{config_.mode};
  modes.insert(modes.end(), config_.fallbacks.begin(), config_.fallbacks.end());
  std::string reasons;
  try {
    device_ = std::make_unique<V4l2Device>(config_.device);
    for (std::size_t i = 0; i < modes.size(); ++i) {
      std::string why_not;
      if (try_mode(modes[i], why_not)) {
        streaming_mode_ = modes[i];
        streaming_since_ = last_frame_at_ = std::chrono::steady_clock::now();
        controls_locked_ = !config_.lock_controls;
        last_sequence_ = -1;
        const std::string detail =
            "streaming " + capture_mode_text(modes[i]) + " from " + device_->card() +
            (i > 0 ? " (fallback " + std::to_string(i) + " of the configuration)" : "");
        say(detail);
        set_state(CameraState::streaming, detail);
        return;
      }
      say(why_not + (i + 1 < modes.size() ? "; trying " + capture_mode_text(modes[i + 1])
                                          : "; no fallback left"));
      reasons += (reasons.empty() ? "" : "; ") + why_not;
    }
    reasons = "no configured mode can stream: " + reasons;
  } catch (const V4l2Error& e) {
    reasons = e.what();
  }
  device_.reset();
  streaming_mode_.reset();
  set_state(reopening ? CameraState::reopening : CameraState::lost, reasons);
}

void V4l2Camera::stop() {
  device_.reset();
  streaming_mode_.reset();
  set_state(CameraState::stopped, "stopped");
}

void V4l2Camera::mark_lost(const std::string& reason) {
  // Closing at once releases the node, so that a replugged camera (or a reloaded driver) can
  // take its place.
  device_.reset();
  streaming_mode_.reset();
  say("lost: " + reason);
  set_state(CameraState::lost, reason);
}

void V4l2Camera::convert(const DequeuedBuffer& buffer, CameraFrame& out) {
  const int w = static_cast<int>(pix_.width), h = static_cast<int>(pix_.height);
  if (config_.native && streaming_mode_->format == CaptureFormat::mjpeg) {
    decoder_.decode(buffer.data, buffer.bytes_used, PixelFormat::yuv420, native_scale_denom_,
                    out.image);
    out.format = PixelFormat::yuv420;
    return;
  }
  if (streaming_mode_->format == CaptureFormat::mjpeg) {
    decoder_.decode(buffer.data, buffer.bytes_used, config_.output, config_.scale_denom, out.image);
    out.format = config_.output;
    return;
  }
  const cv::Mat yuyv(h, w, CV_8UC2, const_cast<unsigned char*>(buffer.data), pix_.bytesperline);
  if (config_.native || config_.output == PixelFormat::yuyv) {
    yuyv.copyTo(out.image);
    out.format = PixelFormat::yuyv;
    return;
  }
  cv::Mat& bgr =
      config_.output == PixelFormat::bgr24 && config_.scale_denom == 1 ? out.image : scratch_;
  cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
  if (config_.output == PixelFormat::bgr24) {
    if (config_.scale_denom != 1) {
      cv::resize(bgr, out.image, cv::Size(w / config_.scale_denom, h / config_.scale_denom), 0, 0,
                 cv::INTER_AREA);
    }
  } else {
    cv::Mat small;
    const cv::Mat* source = &bgr;
    if (config_.scale_denom != 1) {
      cv::resize(bgr, small, cv::Size(w / config_.scale_denom, h / config_.scale_denom), 0, 0,
                 cv::INTER_AREA);
      source = &small;
    }
    cv::cvtColor(*source, out.image, cv::COLOR_BGR2YUV_I420);
  }
  out.format = config_.output;
}

std::int64_t V4l2Camera::frame_time_us(const DequeuedBuffer& buffer) {
  if (buffer.monotonic_timestamp) return buffer.t_us;
  const std::int64_t now_us = monotonic_now_us();
  // A driver that copies its writer's stamps (v4l2loopback) flags them as copied; a writer on
  // the monotonic clock gives stamps of the last moments, which are as good as the kernel's.
  const bool recent_monotonic = buffer.t_us <= now_us && now_us - buffer.t_us < 5'000'000;
  if (!warned_timestamps_) {
    std::ostringstream text;
    text << "the driver does not flag its timestamps as monotonic (flags 0x" << std::hex
         << buffer.timestamp_flags << std::dec << "); "
         << (recent_monotonic ? "they are recent on the monotonic clock, so they are used"
                              : "using the time frames are dequeued instead");
    say(text.str());
    warned_timestamps_ = true;
  }
  return recent_monotonic ? buffer.t_us : now_us;
}

CaptureStatus V4l2Camera::next(CameraFrame& out, std::chrono::milliseconds timeout) {
  if (!device_) return CaptureStatus::lost;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool poll_error = false;
  while (true) {
    DequeuedBuffer buffer;
    bool got = false;
    try {
      got = device_->dequeue(buffer);
    } catch (const V4l2Error& e) {
      mark_lost(e.what());
      return CaptureStatus::lost;
    }
    if (!got && poll_error) {
      mark_lost("the device reported an error and delivers no frames");
      return CaptureStatus::lost;
    }
    if (got) {
      const auto now = std::chrono::steady_clock::now();
      last_frame_at_ = now;
      std::uint64_t dropped = 0;
      if (last_sequence_ >= 0 && buffer.sequence > last_sequence_ + 1) {
        dropped = static_cast<std::uint64_t>(buffer.sequence - last_sequence_ - 1);
      }
      last_sequence_ = buffer.sequence;
      bool delivered = !buffer.error;
      if (delivered) {
        try {
          convert(buffer, out);
        } catch (const MjpegError&) {
          delivered = false;  // a torn frame is a dropped frame, not a lost camera
        }
      }
      try {
        device_->requeue(buffer.index);
      } catch (const V4l2Error& e) {
        mark_lost(e.what());
        return CaptureStatus::lost;
      }
      {
        std::lock_guard lock(health_mutex_);
        health_.dropped += dropped + (delivered ? 0 : 1);
        if (delivered) ++health_.frames;
      }
      if (!controls_locked_ && now - streaming_since_ >= config_.settle) {
        controls_locked_ = true;
        for (const auto& line : lock_automatic_controls(*device_)) say(line);
      }
      if (!delivered) continue;
      out.t_us = frame_time_us(buffer);
      out.sequence = buffer.sequence;
      return CaptureStatus::frame;
    }

    const auto now = std::chrono::steady_clock::now();
    if (now - last_frame_at_ >= config_.stall_timeout) {
      std::error_code ignored;
      mark_lost(std::filesystem::exists(config_.device, ignored)
                    ? "no frame for " + std::to_string(config_.stall_timeout.count()) +
                          " ms (stalled stream)"
                    : "the device node " + config_.device.string() + " vanished (unplugged)");
      return CaptureStatus::lost;
    }
    if (now >= deadline) return CaptureStatus::timeout;
    const auto wait = std::min(deadline, last_frame_at_ + config_.stall_timeout) - now;
    pollfd p{device_->fd(), POLLIN, 0};
    const int ms = static_cast<int>(std::chrono::ceil<std::chrono::milliseconds>(wait).count());
    const int r = ::poll(&p, 1, ms);
    if (r < 0 && errno != EINTR) {
      mark_lost(std::string("poll: ") + std::strerror(errno));
      return CaptureStatus::lost;
    }
    // An error with no frame: the next DQBUF names it (ENODEV, EIO), or the device gave up.
    poll_error = r > 0 && (p.revents & (POLLERR | POLLHUP | POLLNVAL)) && !(p.revents & POLLIN);
  }
}

}  // namespace handgrid::drivers
