#include "algorithms/recognition/gap_bridge.hpp"

namespace handgrid::recognition {

void GapBridge::release_front(std::vector<cv::Vec3d>& out) {
  if (!pending_.front()) {
    // Fill from the next valid sample within reach; interpolate when one came before too.
    std::size_t next = 1;
    while (next < pending_.size() && !pending_[next]) ++next;
    if (next < pending_.size() && last_released_) {
      const double w = 1.0 / static_cast<double>(next + 1);
      pending_.front() = (1.0 - w) * *last_released_ + w * *pending_[next];
    } else if (last_released_) {
      pending_.front() = *last_released_;
    } else if (next < pending_.size()) {
      pending_.front() = *pending_[next];
    } else {
      // No position seen yet at all: the table origin, the same every time.
      pending_.front() = cv::Vec3d(0, 0, 0);
    }
  }
  last_released_ = *pending_.front();
  out.push_back(*last_released_);
  pending_.pop_front();
}

void GapBridge::push(const std::optional<cv::Vec3d>& position_m, std::vector<cv::Vec3d>& out) {
  pending_.push_back(position_m);
  while (static_cast<int>(pending_.size()) > max_gap_) release_front(out);
}

void GapBridge::finish(std::vector<cv::Vec3d>& out) {
  while (!pending_.empty()) release_front(out);
  last_released_.reset();
}

}  // namespace handgrid::recognition
