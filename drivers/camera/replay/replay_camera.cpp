// Replay back end: paces recorded frames on the steady clock and loops with continuous time.
#include "drivers/camera/replay/replay_camera.hpp"

#include <algorithm>
#include <stdexcept>
#include <thread>

namespace handgrid::drivers {

ReplayClock::ReplayClock() : start_(std::chrono::steady_clock::now()) {}

ReplayCamera::ReplayCamera(std::shared_ptr<const formats::RecordingReader> recording,
                           std::size_t camera_index, ReplayOptions options,
                           std::shared_ptr<const ReplayClock> clock)
    : recording_(std::move(recording)),
      camera_index_(camera_index),
      options_(options),
      clock_(std::move(clock)) {
  if (camera_index_ >= recording_->info().cameras.size()) {
    throw std::invalid_argument("replay camera index out of range for " +
                                recording_->dir().string());
  }
  if (recording_->frames().empty()) {
    throw std::invalid_argument("recording " + recording_->dir().string() + " has no frames");
  }
}

std::string ReplayCamera::name() const {
  return "replay:" + recording_->info().cameras[camera_index_];
}

void ReplayCamera::start() { running_ = true; }

void ReplayCamera::stop() { running_ = false; }

CaptureStatus ReplayCamera::next(CameraFrame& out, std::chrono::milliseconds timeout) {
  if (!running_) return CaptureStatus::lost;
  const auto& frames = recording_->frames();
  if (position_ >= frames.size()) {
    if (!options_.loop) return CaptureStatus::finished;
    // One nominal frame period between the last frame and the first of the next pass keeps the
    // looped timeline strictly monotonic.
    const std::int64_t period_us = 1'000'000 / std::max(1, recording_->info().fps);
    loop_offset_us_ += frames.back().t_us - frames.front().t_us + period_us;
    position_ = 0;
  }
  const formats::FrameStamp& stamp = frames[position_];
  const std::int64_t t_us = stamp.t_us - frames.front().t_us + loop_offset_us_;
  if (options_.recorded_speed) {
    const auto due = clock_->start() + std::chrono::microseconds(t_us);
    const auto now = std::chrono::steady_clock::now();
    if (due - now > timeout) {
      std::this_thread::sleep_for(timeout);
      return CaptureStatus::timeout;
    }
    std::this_thread::sleep_until(due);
  }
  out.image = recording_->read_image(camera_index_, stamp.frame);
  out.format = PixelFormat::bgr24;
  out.t_us = t_us;
  out.sequence = sequence_++;
  ++position_;
  return CaptureStatus::frame;
}

}  // namespace handgrid::drivers
