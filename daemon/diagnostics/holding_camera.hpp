// cameras.replay.hold_after_frames: a camera that delivers its source's first N frames and then
// holds, every next() timing out as a hung driver's would, while still saying it streams. The
// frame loop then stops moving on, which is what the stall fault, the lights and the systemd
// watchdog are there to catch; integrators use it to check them on site.
#pragma once

#include "drivers/camera/camera.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

namespace handgrid::daemon {

class HoldingCamera : public drivers::Camera {
 public:
  HoldingCamera(std::unique_ptr<drivers::Camera> source, std::uint64_t hold_after_frames)
      : source_(std::move(source)), hold_after_frames_(hold_after_frames) {}

  std::string name() const override { return source_->name(); }
  void start() override { source_->start(); }
  void stop() override { source_->stop(); }
  drivers::CaptureStatus next(drivers::CameraFrame& out,
                              std::chrono::milliseconds timeout) override {
    if (delivered_ >= hold_after_frames_) {
      std::this_thread::sleep_for(timeout);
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
  std::unique_ptr<drivers::Camera> source_;
  std::uint64_t hold_after_frames_;
  std::uint64_t delivered_ = 0;  // the capture thread's alone
};

}  // namespace handgrid::daemon
