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
  bool one_camera = false;      // tracked from one camera: depth held, not measured
  double position_sigma_m = 0;  // the tracker's uncertainty along its least certain direction
  double position_m[3] = {0, 0, 0};
  double velocity_m_s[3] = {0, 0, 0};
  HandRecognition recognition;
};

// A coarse top view of the occupancy likelihood, for the console's `grid`: per block of grid
// columns the largest likelihood over z, 0 (none) to 255 (1.0). Row 0 is the lowest y (the
// worker's side), column 0 the lowest x. Fixed size, so the snapshot stays plain data.
struct GridTopView {
  static constexpr int kMaxColumns = 44;
  static constexpr int kMaxRows = 22;
  std::uint8_t columns = 0;  // 0 until the first tracked pair
  std::uint8_t rows = 0;
  std::uint8_t level[kMaxRows][kMaxColumns] = {};
};

// Every frame set tracked counts: a pair, or one camera's frame while the other is lost.
struct PipelineSnapshot {
  std::uint64_t pairs_processed = 0;     // 0 until the first frame set has been tracked
  std::int64_t t_us = 0;                 // capture time of the last frame set
  int cameras_in_set = 0;                // cameras in the last frame set: 2, or 1 with one lost
  std::uint64_t single_camera_sets = 0;  // frame sets tracked from one camera, since start
  double fps = 0;                        // frame pairs per second, smoothed
  double track_us = 0;                   // tracker time per pair, smoothed
  double recognise_us = 0;               // recogniser time per pair, smoothed
  double loop_us = 0;                    // the whole loop per pair (tracker, recogniser, hand-offs)
  HandSnapshot left;
  HandSnapshot right;
  std::uint64_t capture_dropped = 0;
  std::uint64_t unpaired_dropped = 0;
  GridTopView grid;
};

}  // namespace handgrid::daemon
