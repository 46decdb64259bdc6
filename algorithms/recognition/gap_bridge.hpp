// Bridges tracker dropouts: an invalid run of up to max_gap frames between two valid ones is
// filled by linear interpolation; a longer one holds the last valid position and, over its last
// max_gap frames, ramps to the next valid one, so that no gap ever ends in a jump. Delays the
// stream by max_gap frames, the longest gap it can still see the end of.
#pragma once

#include <opencv2/core.hpp>

#include "algorithms/recognition/ring_queue.hpp"

#include <optional>
#include <vector>

namespace handgrid::recognition {

class GapBridge {
 public:
  explicit GapBridge(int max_gap) : max_gap_(max_gap) {}

  void push(const std::optional<cv::Vec3d>& position_m, std::vector<cv::Vec3d>& out);
  void finish(std::vector<cv::Vec3d>& out);

 private:
  void release_front(std::vector<cv::Vec3d>& out);

  int max_gap_;
  RingQueue<std::optional<cv::Vec3d>> pending_;
  std::optional<cv::Vec3d> last_released_;
};

}  // namespace handgrid::recognition
