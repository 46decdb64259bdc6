// Turns a tower's plan into both hands' motion: each take starts as soon as its hand is free
// (after a short hesitation) but late enough that it reaches the tower only once the previous
// part is in place, so the free hand anticipates the next take while the other one assembles.
// The free hand may steady the tower during the other hand's placement.
#pragma once

#include "simulator/motion/hand_timeline.hpp"
#include "simulator/motion/motion_context.hpp"
#include "simulator/motion/task_plan.hpp"

#include <vector>

namespace handgrid::sim {

struct TowerEvents {
  double start_s = 0.0;
  double end_s = 0.0;                // both hands idle again; the next tower starts here
  std::vector<double> cube_pick_s;   // per cube: closed on it at the slide
  std::vector<double> cube_place_s;  // per cube: down on the tower
};

// Both timelines must end at or before start_s; both end exactly at the returned end_s.
TowerEvents choreograph_tower(const MotionContext& context, const TowerPlan& plan, double start_s,
                              HandTimeline& left, HandTimeline& right);

}  // namespace handgrid::sim
