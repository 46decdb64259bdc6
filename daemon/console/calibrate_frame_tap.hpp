// Copies of the daemon's camera frames for the console's calibration and self-test commands.
// The capture threads own the cameras; they hand a copy to the tap only while a command watches
// that camera, so tracking pays nothing the rest of the time.
#pragma once

#include "drivers/camera/camera.hpp"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace handgrid::daemon {

class FrameTap : public std::enable_shared_from_this<FrameTap> {
 public:
  explicit FrameTap(std::size_t cameras);

  std::size_t cameras() const { return slots_.size(); }
  // Capture thread: keeps a copy of the frame when a watcher is waiting for this camera.
  void publish(std::size_t camera, const drivers::CameraFrame& frame);
  // A Camera whose next() returns the frames published from now on; watching ends with it.
  std::unique_ptr<drivers::Camera> watch(std::size_t camera);
  // Whether a calibration or self-test is watching `camera`: the capture thread then asks for
  // full-size frames, since the calibration is for the cameras' full size.
  bool watched(std::size_t camera) const { return slots_[camera]->watchers.load() > 0; }

 private:
  friend class TappedCamera;
  struct Slot {
    std::mutex mutex;
    std::condition_variable published;
    drivers::CameraFrame latest;
    std::uint64_t count = 0;
    std::atomic<int> watchers{0};
  };
  std::vector<std::unique_ptr<Slot>> slots_;
};

}  // namespace handgrid::daemon
