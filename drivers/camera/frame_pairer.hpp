// Pairs frames of two cameras by capture time. Bounded: each side holds at most `depth` frames,
// so a camera that runs ahead or stops costs dropped frames, never memory; its slots are
// allocated once, so pairing allocates nothing per frame.
#pragma once

#include "drivers/camera/camera.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace handgrid::drivers {

// Frames of both cameras, or of one when the other is lost: the absent camera's image is empty.
struct FramePair {
  std::array<CameraFrame, 2> frames;
  std::int64_t t_us = 0;  // mean of the two capture times; the one frame's time when single
};

struct PairingCounters {
  std::uint64_t pairs = 0;
  std::uint64_t unpaired_dropped = 0;  // frames with no partner within tolerance
  std::uint64_t overflow_dropped = 0;  // frames pushed out because a side was full
  std::uint64_t singles = 0;           // one-camera frame sets (pop_single)
};

class FramePairer {
 public:
  // tolerance_us: two frames pair when their capture times differ by at most this much; half a
  // frame period by default in the daemon's configuration.
  explicit FramePairer(std::int64_t tolerance_us, std::size_t depth = 4);

  void push(std::size_t camera, CameraFrame frame);
  // The oldest pair that can be formed, or nothing yet.
  std::optional<FramePair> pop();
  // The oldest frame of `camera` alone, for when its partner is lost and nothing can pair.
  std::optional<FramePair> pop_single(std::size_t camera);
  const PairingCounters& counters() const { return counters_; }
  std::size_t pending(std::size_t camera) const { return pending_.at(camera).count; }

 private:
  // Up to `depth` frames, oldest at `head`.
  struct Side {
    std::vector<CameraFrame> slots;
    std::size_t head = 0;
    std::size_t count = 0;
    CameraFrame& front() { return slots[head]; }
    void pop_front() {
      head = (head + 1) % slots.size();
      --count;
    }
  };

  std::int64_t tolerance_us_;
  std::size_t depth_;
  std::array<Side, 2> pending_;
  PairingCounters counters_;
};

}  // namespace handgrid::drivers
