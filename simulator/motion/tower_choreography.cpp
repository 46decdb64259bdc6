// Scheduling a tower's takes over the two hands.
#include "simulator/motion/tower_choreography.hpp"

#include "simulator/motion/hand_targets.hpp"
#include "simulator/motion/idle_motion.hpp"
#include "simulator/motion/take_motion.hpp"
#include "simulator/motion/transport.hpp"

#include <algorithm>

namespace handgrid::sim {
namespace {

constexpr double kSteadyWidth_m = 0.04;

// When a take must leave its start point so that it reaches the tower no earlier than free_s.
double take_start_s(const MotionContext& context, const DrawnTake& take, double ready_s,
                    double tower_ready_s, Hand hand, const HandTimeline& timeline) {
  const double direct_s =
      tower_ready_s - time_to_tower_s(context, take, timeline.end_pose().palm_m);
  const double start_s = std::max(ready_s, direct_s);
  const cv::Vec3d from = idle_end_estimate_m(context, hand, start_s, timeline);
  return std::max(ready_s, tower_ready_s - time_to_tower_s(context, take, from));
}

// The free hand holds the tower from arrive_s (the other hand arrives above it) until release_s.
void steady_tower(const MotionContext& context, Hand hand, int cubes_on_tower, double arrive_s,
                  double release_s, HandTimeline& timeline) {
  HandPose hold = timeline.end_pose();
  hold.palm_m = steady_point(context, cubes_on_tower, hand);
  hold.grasp = 0.55;
  hold.pinch = 0.0;
  hold.pitch_rad = -0.1;
  const double variation = context.random.lognormal_factor(context.style.movement_time_sd_log);
  const auto approach_s = [&](const cv::Vec3d& from) {
    return transport_duration_s(context, from, hold.palm_m,
                                transport_detour_m(context, hand, from, hold.palm_m, Load::empty),
                                kSteadyWidth_m, variation);
  };
  const double planned_s = approach_s(timeline.end_pose().palm_m);
  const cv::Vec3d from = idle_end_estimate_m(context, hand, arrive_s - planned_s, timeline);
  const double leave_s = arrive_s - approach_s(from);
  if (leave_s < timeline.end_s() + 0.05 || release_s - arrive_s < 0.5) return;
  fill_idle(context, hand, leave_s, timeline);
  // The wait may have ended somewhere else than estimated; the hand then arrives a little late.
  const cv::Vec3d start = timeline.end_pose().palm_m;
  hold.yaw_rad = heading_yaw_rad(context, hand, start, hold.palm_m);
  timeline.move(Action::idle, hold, approach_s(start),
                transport_detour_m(context, hand, start, hold.palm_m, Load::empty), 0.8);
  // Holding is not perfectly still: the tower is pushed by the other hand.
  while (release_s - timeline.end_s() > 1e-9) {
    const double left_s = release_s - timeline.end_s();
    double duration_s = context.random.uniform(0.3, 0.7);
    if (left_s < duration_s + 0.3) duration_s = left_s;
    HandPose nudge = hold;
    nudge.palm_m += cv::Vec3d(context.random.bounded_normal(0.0, 0.003, 2.0),
                              context.random.bounded_normal(0.0, 0.003, 2.0),
                              context.random.bounded_normal(0.0, 0.002, 2.0));
    timeline.move(Action::assemble, nudge, duration_s);
  }
}

}  // namespace

TowerEvents choreograph_tower(const MotionContext& context, const TowerPlan& plan, double start_s,
                              HandTimeline& left, HandTimeline& right) {
  const SubjectStyle& style = context.style;
  TowerEvents events;
  events.start_s = start_s;
  const double lead_in_end_s = start_s + style.tower_pause_s * context.random.lognormal_factor(0.3);
  double tower_free_s = lead_in_end_s;
  int cubes_on_tower = 0;

  for (const Step& step : plan.steps) {
    HandTimeline& timeline = step.hand == Hand::left ? left : right;
    const DrawnTake take = draw_take(context, step, cubes_on_tower);
    const double ready_s =
        std::max(lead_in_end_s, timeline.end_s()) +
        std::min(context.random.exponential(style.pause_mean_s), 3.0 * style.pause_mean_s);
    const double tower_ready_s = tower_free_s + context.random.uniform(0.05, 0.3);
    fill_idle(context, step.hand,
              take_start_s(context, take, ready_s, tower_ready_s, step.hand, timeline), timeline);
    // The idle motion may end a little off its estimate; wait out any remaining head start.
    const double early_s = tower_ready_s - timeline.end_s() -
                           time_to_tower_s(context, take, timeline.end_pose().palm_m);
    if (early_s > 0.0) fill_idle(context, step.hand, timeline.end_s() + early_s, timeline);

    const TakeTimes times = append_take(context, take, timeline);
    tower_free_s = times.done_s;
    if (step.kind == TakeKind::cube) {
      events.cube_pick_s.push_back(times.pick_s);
      events.cube_place_s.push_back(times.place_s);
      ++cubes_on_tower;
    }

    const bool right_places_cube = step.kind == TakeKind::cube;
    const bool left_inserts_bolt = step.kind == TakeKind::bolt && step.hand == Hand::left;
    const double steady_probability = right_places_cube   ? style.steady_cube_probability
                                      : left_inserts_bolt ? style.steady_bolt_probability
                                                          : 0.0;
    if (context.random.chance(steady_probability)) {
      const Hand helper = step.hand == Hand::left ? Hand::right : Hand::left;
      HandTimeline& helper_timeline = helper == Hand::left ? left : right;
      // Lets go just before the working hand lifts off.
      const double release_s = times.done_s - 0.25 * style.assemble_slowness / style.speed_factor;
      steady_tower(context, helper, right_places_cube ? cubes_on_tower - 1 : cubes_on_tower,
                   times.arrive_s, release_s, helper_timeline);
    }
  }

  events.end_s = std::max(left.end_s(), right.end_s()) + context.random.uniform(0.3, 0.8);
  fill_idle(context, Hand::left, events.end_s, left);
  fill_idle(context, Hand::right, events.end_s, right);
  return events;
}

}  // namespace handgrid::sim
