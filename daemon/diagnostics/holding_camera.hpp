// cameras.replay.hold_after_frames: a camera that delivers its source's first N frames and then
// holds, every next() timing out as a hung driver's would, while still saying it streams. The
// frame loop then stops moving on, which is what the stall fault, the lights and the systemd
// watchdog are there to catch; integrators use it to check them on site. Held on one camera
// (cameras.replay.hold_camera) the other camera tracks alone and the health is degraded; with
// cameras.replay.hold_for_ms the camera delivers again after the hold, as a replugged one.
#pragma once

#include "drivers/camera/camera.hpp"

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <thread>

namespace handgrid::daemon {

class HoldingCamera : public drivers::Camera {
 public:
  // hold_for: how long the hold lasts; zero holds for good.
  HoldingCamera(std::unique_ptr<drivers::Camera> source, std::uint64_t hold_after_frames,
                std::chrono::microseconds hold_for = std::chrono::microseconds(0))
      : source_(std::move(source)), hold_after_frames_(hold_after_frames), hold_for_(hold_for) {}

  std::string name() const override { return source_->name(); }
  void start() override { source_->start(); }
  void stop() override { source_->stop(); }
  drivers::CaptureStatus next(drivers::CameraFrame& out,
                              std::chrono::milliseconds timeout) override {
    if (delivered_ >= hold_after_frames_ && !released()) {
      if (hold_for_.count() == 0) {
        std::this_thread::sleep_for(timeout);
        return drivers::CaptureStatus::timeout;
      }
      // A hold that ends skips the frames it covers, as a replugged camera has none of them:
      // its source runs on and what it delivers is thrown away.
      if (!held_since_) held_since_ = std::chrono::steady_clock::now();
      source_->next(out, timeout);
      return drivers::CaptureStatus::timeout;
    }
    const auto status = source_->next(out, timeout);
    if (status == drivers::CaptureStatus::frame) ++delivered_;
    return status;
  }
  bool is_live() const override { return source_->is_live(); }
  void request_scale(int scale_denom) override { source_->request_scale(scale_denom); }
  drivers::CameraHealth health() const override { return source_->health(); }

 private:
  bool released() const {
    return held_since_ && std::chrono::steady_clock::now() - *held_since_ >= hold_for_;
  }

  std::unique_ptr<drivers::Camera> source_;
  std::uint64_t hold_after_frames_;
  std::chrono::microseconds hold_for_;
  // The capture thread's alone.
  std::uint64_t delivered_ = 0;
  std::optional<std::chrono::steady_clock::time_point> held_since_;
};

}  // namespace handgrid::daemon
