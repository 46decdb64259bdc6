// What the tracking loop publishes after every frame pair, for outputs and the console.
#pragma once

#include <cstdint>

namespace handgrid::daemon {

struct HandSnapshot {
  bool valid = false;
  double position_m[3] = {0, 0, 0};
  double velocity_m_s[3] = {0, 0, 0};
};

struct PipelineSnapshot {
  std::uint64_t pairs_processed = 0;  // 0 until the first pair has been tracked
  std::int64_t t_us = 0;              // capture time of the last pair
  double fps = 0;                     // frame pairs per second, smoothed
  double track_us = 0;                // tracker time per pair, smoothed
  HandSnapshot left;
  HandSnapshot right;
  std::uint64_t capture_dropped = 0;
  std::uint64_t unpaired_dropped = 0;
};

}  // namespace handgrid::daemon
