// Plays one camera of a handgrid-recording/1 directory as if it were live.
#pragma once

#include "drivers/camera/camera.hpp"
#include "formats/recording.hpp"

#include <chrono>
#include <memory>

namespace handgrid::drivers {

struct ReplayOptions {
  bool loop = true;            // restart at the first frame after the last
  bool recorded_speed = true;  // false: deliver frames as fast as the reader asks for them
};

// Cameras of one recording share a start instant so that their paced frames stay paired.
class ReplayClock {
 public:
  ReplayClock();
  std::chrono::steady_clock::time_point start() const { return start_; }

 private:
  std::chrono::steady_clock::time_point start_;
};

class ReplayCamera : public Camera {
 public:
  ReplayCamera(std::shared_ptr<const formats::RecordingReader> recording, std::size_t camera_index,
               ReplayOptions options, std::shared_ptr<const ReplayClock> clock);

  std::string name() const override;
  void start() override;
  void stop() override;
  CaptureStatus next(CameraFrame& out, std::chrono::milliseconds timeout) override;
  bool is_live() const override { return options_.recorded_speed; }

 private:
  std::shared_ptr<const formats::RecordingReader> recording_;
  std::size_t camera_index_;
  ReplayOptions options_;
  std::shared_ptr<const ReplayClock> clock_;
  std::size_t position_ = 0;         // index into the recording's frames
  std::int64_t loop_offset_us_ = 0;  // added to t_us on every pass after the first
  std::int64_t sequence_ = 0;
  bool running_ = false;
};

}  // namespace handgrid::drivers
