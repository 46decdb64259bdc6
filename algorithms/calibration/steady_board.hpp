// Live capture picks a view only once the board is held still: a board moving while the sensor
// exposes smears its corners along the motion, and the rolling shutter of a webcam bends it.
#pragma once

#include "algorithms/calibration/corner_detection.hpp"

namespace handgrid::calibration {

struct SteadyLimits {
  int frames = 4;               // consecutive detections that must agree
  double max_motion_px = 0.75;  // mean corner motion between two of them
};

class SteadyBoard {
 public:
  explicit SteadyBoard(SteadyLimits limits = {}) : limits_(limits) {}

  // Feeds the next frame's detection; true when it completes a run of `frames` still ones. The
  // run then starts over, so a board held still is offered again only every `frames` frames.
  bool update(const BoardDetection& detection);

 private:
  SteadyLimits limits_;
  BoardView previous_;
  int still_frames_ = 0;
};

}  // namespace handgrid::calibration
