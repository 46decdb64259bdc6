// One instant of the simulated worker: what the motion model produces and the renderer draws.
#pragma once

#include "algorithms/core/action.hpp"

#include <opencv2/core.hpp>

#include <cstdint>

namespace handgrid::sim {

struct HandState {
  bool present = true;      // false when the hand is out of the scene (under the desk, away)
  cv::Vec3d palm_m{};       // palm centre, world frame: the point truth.csv reports
  double grasp = 0.0;       // finger closure: 0 open flat hand, 1 closed fist / pinch
  double pinch = 0.0;       // 0 power grasp shape, 1 thumb-index pinch shape (for bolts)
  double yaw_rad = 0.0;     // heading of the hand about z; 0 = fingers pointing +y
  double pitch_rad = -0.3;  // fingers tilted down (negative) or up
};

struct WorkerFrame {
  std::int64_t t_us = 0;
  HandState left;
  HandState right;
  Action left_action = Action::idle;
  Action right_action = Action::idle;
  int tower_cubes = 0;   // cubes already on the tower (drawn by the renderer)
  int cube_in_hand = 0;  // 1 when the right hand carries a cube (drawn at the hand)
};

}  // namespace handgrid::sim
