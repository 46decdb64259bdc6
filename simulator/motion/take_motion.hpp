// One take of the tower task for one hand: reach to the slide or the box, grasp, carry to the
// tower (retract) and the fine assemble motion there. A take is drawn first (targets and timing
// variation), so that the scheduler can ask when it would reach the tower, and appended later.
#pragma once

#include "simulator/motion/hand_timeline.hpp"
#include "simulator/motion/motion_context.hpp"
#include "simulator/motion/task_plan.hpp"

#include <opencv2/core.hpp>

namespace handgrid::sim {

struct DrawnTake {
  Step step;
  int cubes_on_tower = 0;  // before this take's cube goes on
  cv::Vec3d pregrasp_m{};  // where the reach ends, just above / in front of the part
  cv::Vec3d grasp_m{};
  cv::Vec3d tower_above_m{};  // where the retract ends
  cv::Vec3d tower_work_m{};   // where the part goes down
  double reach_variation = 1.0;
  double grasp_s = 0.0;
  double retract_s = 0.0;
};

struct TakeTimes {
  double reach_start_s = 0.0;
  double grasp_start_s = 0.0;
  double pick_s = 0.0;  // fingers closed: the part travels with the hand from here
  double arrive_s = 0.0;
  double place_s = 0.0;  // the part is down on the tower
  double done_s = 0.0;   // assemble finished, the hand free again
};

DrawnTake draw_take(const MotionContext& context, const Step& step, int cubes_on_tower);

double reach_duration_s(const MotionContext& context, const DrawnTake& take,
                        const cv::Vec3d& from_m);
// Time from leaving from_m to arriving above the tower.
double time_to_tower_s(const MotionContext& context, const DrawnTake& take,
                       const cv::Vec3d& from_m);

// Appends reach, grasp, retract and assemble at the end of the timeline.
TakeTimes append_take(const MotionContext& context, const DrawnTake& take, HandTimeline& timeline);

}  // namespace handgrid::sim
