// What the tracking loop publishes after every frame pair, for outputs and the console.
#pragma once

#include "algorithms/core/action.hpp"

#include <cstdint>

namespace handgrid::daemon {

// The recognised action of the latest decided frame, which lags the tracking by the decoder's
// latency; `decided` stays false until the first decision, and when recognition is off.
struct HandRecognition {
  bool decided = false;
  Action action = Action::idle;
  double confidence = 0;
  std::uint64_t steps_completed = 0;  // actions that have ended, counted from the start
  Action last_step = Action::idle;
  double last_step_duration_s = 0;
};

struct HandSnapshot {
  bool valid = false;
  double position_m[3] = {0, 0, 0};
  double velocity_m_s[3] = {0, 0, 0};
  HandRecognition recognition;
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
