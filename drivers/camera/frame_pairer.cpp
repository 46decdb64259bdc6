// Greedy pairing of the two oldest frames: the older of two heads that are too far apart can
// never pair with anything later, so it is dropped.
#include "drivers/camera/frame_pairer.hpp"

#include <stdexcept>

namespace handgrid::drivers {

FramePairer::FramePairer(std::int64_t tolerance_us, std::size_t depth)
    : tolerance_us_(tolerance_us), depth_(depth) {
  if (depth_ == 0) throw std::invalid_argument("FramePairer depth must be at least 1");
  for (Side& side : pending_) side.slots.resize(depth_);
}

void FramePairer::push(std::size_t camera, CameraFrame frame) {
  auto& side = pending_.at(camera);
  if (side.count >= depth_) {
    side.pop_front();
    ++counters_.overflow_dropped;
  }
  side.slots[(side.head + side.count) % depth_] = std::move(frame);
  ++side.count;
}

std::optional<FramePair> FramePairer::pop() {
  while (pending_[0].count > 0 && pending_[1].count > 0) {
    CameraFrame& a = pending_[0].front();
    CameraFrame& b = pending_[1].front();
    const std::int64_t gap_us = a.t_us - b.t_us;
    if (gap_us > tolerance_us_) {
      pending_[1].pop_front();
      ++counters_.unpaired_dropped;
      continue;
    }
    if (-gap_us > tolerance_us_) {
      pending_[0].pop_front();
      ++counters_.unpaired_dropped;
      continue;
    }
    FramePair pair;
    pair.t_us = a.t_us + (b.t_us - a.t_us) / 2;
    pair.frames[0] = std::move(a);
    pair.frames[1] = std::move(b);
    pending_[0].pop_front();
    pending_[1].pop_front();
    ++counters_.pairs;
    return pair;
  }
  return std::nullopt;
}

std::optional<FramePair> FramePairer::pop_single(std::size_t camera) {
  auto& side = pending_.at(camera);
  if (side.count == 0) return std::nullopt;
  FramePair single;
  single.t_us = side.front().t_us;
  single.frames[camera] = std::move(side.front());
  side.pop_front();
  ++counters_.singles;
  return single;
}

}  // namespace handgrid::drivers
