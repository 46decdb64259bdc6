// Replay back end: paces recorded frames on the steady clock and loops with continuous time.
#include "drivers/camera/replay/replay_camera.hpp"

#include <opencv2/imgcodecs.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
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
  if (!options_.native) return;
  std::uintmax_t largest = 0;
  for (const formats::FrameStamp& stamp : recording_->frames()) {
    const std::filesystem::path path = recording_->image_path(camera_index_, stamp.frame);
    largest = std::max(largest, std::filesystem::file_size(path));
    files_.push_back({path.string(), path.extension() == ".jpg"});
  }
  bytes_.resize(static_cast<std::size_t>(largest));
}

void ReplayCamera::request_scale(int scale_denom) {
  if (scale_denom == 1 || scale_denom == 2 || scale_denom == 4 || scale_denom == 8) {
    scale_denom_ = scale_denom;
  }
}

void ReplayCamera::read_native(const ImageFile& file, CameraFrame& out) {
  // POSIX reads into the one buffer: an ifstream would allocate its own for every frame.
  const int fd = ::open(file.path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw std::runtime_error(file.path + ": cannot be opened: " + std::strerror(errno) +
                             " (was the recording changed while it plays?)");
  }
  std::size_t size = 0;
  while (size < bytes_.size()) {
    const ssize_t n = ::read(fd, bytes_.data() + size, bytes_.size() - size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    size += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (file.jpeg) {
    decoder_.decode(bytes_.data(), size, PixelFormat::yuv420, scale_denom_, out.image);
    out.format = PixelFormat::yuv420;
    return;
  }
  cv::imdecode(cv::Mat(1, static_cast<int>(size), CV_8U, bytes_.data()), cv::IMREAD_COLOR,
               &out.image);
  if (out.image.cols != recording_->info().width || out.image.rows != recording_->info().height) {
    throw std::runtime_error(file.path + ": cannot be decoded as a " +
                             std::to_string(recording_->info().width) + "x" +
                             std::to_string(recording_->info().height) + " image");
  }
  out.format = PixelFormat::bgr24;
}

std::string ReplayCamera::name() const {
  return "replay:" + recording_->info().cameras[camera_index_];
}

void ReplayCamera::start() { running_ = true; }

void ReplayCamera::stop() { running_ = false; }

CameraHealth ReplayCamera::health() const {
  CameraHealth health;
  // A replay cannot fail; before start() and after stop() it says nothing (unknown), so that the
  // health state machine never reads a replay being set up or taken down as a lost camera.
  health.state = running_ ? CameraState::streaming : CameraState::unknown;
  health.frames = delivered_;
  health.dropped = skipped_;
  health.detail = std::string("replaying ") + recording_->info().cameras[camera_index_] +
                  (options_.recorded_speed ? " at the recorded rate" : " as fast as it is taken") +
                  (options_.loop ? ", looping" : "");
  return health;
}

bool ReplayCamera::wrap_at_end() {
  const auto& frames = recording_->frames();
  if (position_ < frames.size()) return true;
  if (!options_.loop) return false;
  // One nominal frame period between the last frame and the first of the next pass keeps the
  // looped timeline strictly monotonic.
  const std::int64_t period_us = 1'000'000 / std::max(1, recording_->info().fps);
  loop_offset_us_ += frames.back().t_us - frames.front().t_us + period_us;
  position_ = 0;
  return true;
}

std::int64_t ReplayCamera::stream_time_us(std::size_t position) const {
  const auto& frames = recording_->frames();
  return frames[position].t_us - frames.front().t_us + loop_offset_us_;
}

void ReplayCamera::skip_overdue_frames() {
  // A live camera read too slowly overwrites its oldest buffers: a frame whose successor is due
  // already is skipped, as a sequence gap. So a reader slower than the recorded rate (a loaded
  // or emulated board) stays on the clock both cameras share, and their frames keep pairing.
  const std::int64_t now_us = std::chrono::duration_cast<std::chrono::microseconds>(
                                  std::chrono::steady_clock::now() - clock_->start())
                                  .count();
  while (position_ + 1 < recording_->frames().size() && stream_time_us(position_ + 1) <= now_us) {
    ++position_;
    ++sequence_;
    ++skipped_;
  }
}

CaptureStatus ReplayCamera::next(CameraFrame& out, std::chrono::milliseconds timeout) {
  if (!running_) return CaptureStatus::lost;
  if (!wrap_at_end()) return CaptureStatus::finished;
  if (options_.recorded_speed) {
    skip_overdue_frames();
    const auto due = clock_->start() + std::chrono::microseconds(stream_time_us(position_));
    const auto now = std::chrono::steady_clock::now();
    if (due - now > timeout) {
      std::this_thread::sleep_for(timeout);
      return CaptureStatus::timeout;
    }
    std::this_thread::sleep_until(due);
  }
  const formats::FrameStamp& stamp = recording_->frames()[position_];
  const std::int64_t t_us = stream_time_us(position_);
  if (options_.native) {
    read_native(files_[position_], out);
  } else {
    out.image = recording_->read_image(camera_index_, stamp.frame);
    out.format = PixelFormat::bgr24;
  }
  out.t_us = t_us;
  out.sequence = sequence_++;
  ++position_;
  ++delivered_;
  return CaptureStatus::frame;
}

}  // namespace handgrid::drivers
