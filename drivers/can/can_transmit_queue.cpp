// Bounded transmit queue of the CAN output (can_transmit_queue.hpp).
#include "drivers/can/can_transmit_queue.hpp"

#include <algorithm>
#include <stdexcept>

namespace handgrid::drivers {

CanTransmitQueue::CanTransmitQueue(std::size_t capacity) : capacity_(capacity) {
  if (capacity_ == 0) throw std::invalid_argument("CAN transmit queue needs room for a frame");
}

void CanTransmitQueue::push(const CanFrame& frame, CanFrameKind kind) {
  if (pending_.size() >= capacity_) {
    const auto oldest_motion = std::find_if(pending_.begin(), pending_.end(), [](const Pending& p) {
      return p.kind == CanFrameKind::motion;
    });
    if (oldest_motion != pending_.end()) {
      pending_.erase(oldest_motion);
      ++counters_.motion_dropped;
    } else if (kind == CanFrameKind::motion) {
      ++counters_.motion_dropped;
      return;
    } else {
      pending_.pop_front();
      ++counters_.other_dropped;
    }
  }
  pending_.push_back({frame, kind});
}

CanSendResult CanTransmitQueue::flush(CanBus& bus) {
  while (!pending_.empty()) {
    const CanSendResult result = bus.send(pending_.front().frame);
    switch (result) {
      case CanSendResult::sent:
        ++counters_.sent;
        pending_.pop_front();
        break;
      case CanSendResult::refused:
        ++counters_.refused;
        pending_.pop_front();
        break;
      case CanSendResult::queue_full:
        return result;
      case CanSendResult::down:
        counters_.discarded_down += pending_.size();
        pending_.clear();
        return result;
    }
  }
  return CanSendResult::sent;
}

}  // namespace handgrid::drivers
