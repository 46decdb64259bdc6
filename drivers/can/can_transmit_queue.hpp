// The CAN output's own bounded transmit queue. When the kernel's queue is full (ENOBUFS) the
// frames wait here; when this one is full too, the oldest pending motion frame (position or
// velocity, soon superseded anyway) is dropped and counted, so sending never blocks and status
// and action frames survive an overloaded bus.
#pragma once

#include "drivers/can/can_bus.hpp"

#include <cstddef>
#include <cstdint>
#include <deque>

namespace handgrid::drivers {

enum class CanFrameKind : std::uint8_t {
  motion,  // hand position and velocity: one per frame pair, the newest is what matters
  other,   // status, actions
};

struct CanTransmitCounters {
  std::uint64_t sent = 0;
  std::uint64_t motion_dropped = 0;  // oldest motion frames pushed out of a full queue
  std::uint64_t other_dropped = 0;   // status/action frames pushed out: only with no motion left
  std::uint64_t refused = 0;         // frames the kernel rejected for good
  std::uint64_t discarded_down = 0;  // pending frames thrown away because the bus went down
};

class CanTransmitQueue {
 public:
  explicit CanTransmitQueue(std::size_t capacity);

  void push(const CanFrame& frame, CanFrameKind kind);
  // Sends pending frames in order until the bus takes no more. A bus that is down empties the
  // queue: its frames are stale by the time it is back.
  CanSendResult flush(CanBus& bus);

  bool empty() const { return pending_.empty(); }
  std::size_t size() const { return pending_.size(); }
  const CanTransmitCounters& counters() const { return counters_; }

 private:
  struct Pending {
    CanFrame frame;
    CanFrameKind kind;
  };
  std::size_t capacity_;
  std::deque<Pending> pending_;
  CanTransmitCounters counters_;
};

}  // namespace handgrid::drivers
