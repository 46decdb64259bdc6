// Only the latest frame is kept: a console command slower than the camera wants the newest
// view, not a queue of old ones.
#include "daemon/console/calibrate_frame_tap.hpp"

#include <stdexcept>
#include <string>

namespace handgrid::daemon {

class TappedCamera : public drivers::Camera {
 public:
  TappedCamera(std::shared_ptr<FrameTap> tap, std::size_t camera)
      : tap_(std::move(tap)), camera_(camera), slot_(*tap_->slots_[camera]) {
    std::lock_guard lock(slot_.mutex);
    seen_ = slot_.count;
    ++slot_.watchers;
  }
  ~TappedCamera() override { --slot_.watchers; }

  std::string name() const override { return "daemon:cam" + std::to_string(camera_); }
  void start() override {}
  void stop() override {}
  drivers::CaptureStatus next(drivers::CameraFrame& out,
                              std::chrono::milliseconds timeout) override {
    std::unique_lock lock(slot_.mutex);
    if (!slot_.published.wait_for(lock, timeout, [&] { return slot_.count != seen_; })) {
      return drivers::CaptureStatus::timeout;
    }
    seen_ = slot_.count;
    out.format = slot_.latest.format;
    out.t_us = slot_.latest.t_us;
    out.sequence = slot_.latest.sequence;
    slot_.latest.image.copyTo(out.image);
    return drivers::CaptureStatus::frame;
  }

 private:
  std::shared_ptr<FrameTap> tap_;  // keeps the slot alive
  std::size_t camera_;
  FrameTap::Slot& slot_;
  std::uint64_t seen_ = 0;
};

FrameTap::FrameTap(std::size_t cameras) {
  for (std::size_t i = 0; i < cameras; ++i) slots_.push_back(std::make_unique<Slot>());
}

void FrameTap::publish(std::size_t camera, const drivers::CameraFrame& frame) {
  if (camera >= slots_.size()) return;
  Slot& slot = *slots_[camera];
  if (slot.watchers.load() == 0) return;
  {
    std::lock_guard lock(slot.mutex);
    frame.image.copyTo(slot.latest.image);
    slot.latest.format = frame.format;
    slot.latest.t_us = frame.t_us;
    slot.latest.sequence = frame.sequence;
    ++slot.count;
  }
  slot.published.notify_all();
}

std::unique_ptr<drivers::Camera> FrameTap::watch(std::size_t camera) {
  if (camera >= slots_.size()) {
    throw std::out_of_range("no camera cam" + std::to_string(camera) + " (there are " +
                            std::to_string(slots_.size()) + ")");
  }
  return std::make_unique<TappedCamera>(shared_from_this(), camera);
}

}  // namespace handgrid::daemon
