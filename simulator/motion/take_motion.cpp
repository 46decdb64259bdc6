// Reach, grasp, retract and assemble as minimum-jerk segments with the hand shape that goes with
// them: open during the reach (pre-shaping), closing at the grasp (power grasp for cubes, pinch
// for bolts), held while carrying, released at the tower.
#include "simulator/motion/take_motion.hpp"

#include "simulator/motion/hand_targets.hpp"
#include "simulator/motion/transport.hpp"

#include <algorithm>

namespace handgrid::sim {
namespace {

// Precision the hand must reach each target with (Fitts' W).
constexpr double kCubeWidth_m = 0.035;
constexpr double kBoltWidth_m = 0.02;
constexpr double kTowerWidth_m = 0.025;

bool is_cube(const DrawnTake& take) { return take.step.kind == TakeKind::cube; }

HandPose pose_at_point(const MotionContext& context, const DrawnTake& take, const cv::Vec3d& from,
                       const cv::Vec3d& to) {
  HandPose pose;
  pose.palm_m = to;
  pose.yaw_rad = heading_yaw_rad(context, take.step.hand, from, to);
  return pose;
}

// Small placement adjustments around a point, slower than transports; z mostly downwards
// (pressing the part home).
void append_fine_motion(const MotionContext& context, HandTimeline& timeline,
                        const cv::Vec3d& centre_m, double amplitude_m, int moves, double move_s) {
  for (int i = 0; i < moves; ++i) {
    HandPose to = timeline.end_pose();
    to.palm_m = centre_m + cv::Vec3d(context.random.bounded_normal(0.0, amplitude_m, 2.0),
                                     context.random.bounded_normal(0.0, amplitude_m, 2.0),
                                     -context.random.uniform(0.0, amplitude_m * 0.6));
    to.yaw_rad += context.random.normal(0.0, 0.04);
    const double duration_s = move_s * context.random.uniform(0.7, 1.4);
    timeline.move(Action::assemble, to, duration_s);
    if (context.random.chance(0.35)) {
      timeline.hold(Action::assemble, move_s * context.random.uniform(0.2, 0.6));
    }
  }
}

}  // namespace

DrawnTake draw_take(const MotionContext& context, const Step& step, int cubes_on_tower) {
  const SubjectStyle& style = context.style;
  DrawnTake take;
  take.step = step;
  take.cubes_on_tower = cubes_on_tower;
  if (step.kind == TakeKind::cube) {
    take.grasp_m = cube_grasp_point(context);
    // Comes in from the worker's side and above, then closes down on the cube.
    take.pregrasp_m = take.grasp_m + cv::Vec3d(0.0, -0.015, 0.025);
    take.tower_work_m = cube_place_point(context, cubes_on_tower);
    take.tower_above_m = take.tower_work_m + cv::Vec3d(0.0, -0.01, 0.025);
    take.grasp_s = style.cube_grasp_s;
  } else {
    take.grasp_m = bolt_grasp_point(context);
    take.pregrasp_m = take.grasp_m + cv::Vec3d(0.0, 0.0, 0.03);
    take.tower_work_m = bolt_insert_point(context, cubes_on_tower, step.hand);
    take.tower_above_m = take.tower_work_m + cv::Vec3d(0.0, -0.005, 0.02);
    take.grasp_s = style.bolt_grasp_s;
  }
  const double ceiling = palm_ceiling_z(context.layout);
  take.tower_above_m[2] = std::min(take.tower_above_m[2], ceiling);
  take.reach_variation = context.random.lognormal_factor(style.movement_time_sd_log);
  take.grasp_s *= context.random.lognormal_factor(style.movement_time_sd_log) / style.speed_factor;
  const cv::Vec3d carry_detour =
      transport_detour_m(context, step.hand, take.grasp_m, take.tower_above_m, Load::carrying);
  // Carrying is a little slower than reaching empty-handed.
  take.retract_s = 1.1 * transport_duration_s(
                             context, take.grasp_m, take.tower_above_m, carry_detour, kTowerWidth_m,
                             context.random.lognormal_factor(style.movement_time_sd_log));
  return take;
}

double reach_duration_s(const MotionContext& context, const DrawnTake& take,
                        const cv::Vec3d& from_m) {
  const cv::Vec3d detour =
      transport_detour_m(context, take.step.hand, from_m, take.pregrasp_m, Load::empty);
  return transport_duration_s(context, from_m, take.pregrasp_m, detour,
                              is_cube(take) ? kCubeWidth_m : kBoltWidth_m, take.reach_variation);
}

double time_to_tower_s(const MotionContext& context, const DrawnTake& take,
                       const cv::Vec3d& from_m) {
  return reach_duration_s(context, take, from_m) + take.grasp_s + take.retract_s;
}

TakeTimes append_take(const MotionContext& context, const DrawnTake& take, HandTimeline& timeline) {
  const SubjectStyle& style = context.style;
  const Hand hand = take.step.hand;
  const bool cube = is_cube(take);
  TakeTimes times;

  times.reach_start_s = timeline.end_s();
  const cv::Vec3d from = timeline.end_pose().palm_m;
  HandPose reach_end = pose_at_point(context, take, from, take.pregrasp_m);
  reach_end.grasp = cube ? 0.0 : 0.1;  // open wide for a cube, thumb and index apart for a bolt
  reach_end.pinch = cube ? 0.0 : 1.0;
  reach_end.pitch_rad = -0.45;
  timeline.move(cube ? Action::reach_cube : Action::reach_bolt, reach_end,
                reach_duration_s(context, take, from),
                transport_detour_m(context, hand, from, take.pregrasp_m, Load::empty), 0.7);

  times.grasp_start_s = timeline.end_s();
  HandPose closed = reach_end;
  closed.palm_m = take.grasp_m;
  closed.grasp = 1.0;
  closed.pitch_rad = cube ? -0.55 : -0.7;
  const Action grasp = cube ? Action::grasp_cube : Action::grasp_bolt;
  timeline.move(grasp, closed, take.grasp_s * 0.7);
  times.pick_s = timeline.end_s();
  timeline.hold(grasp, take.grasp_s * 0.3);

  HandPose carried = pose_at_point(context, take, take.grasp_m, take.tower_above_m);
  carried.grasp = 1.0;
  carried.pinch = closed.pinch;
  carried.pitch_rad = -0.3;
  timeline.move(cube ? Action::retract_cube : Action::retract_bolt, carried, take.retract_s,
                transport_detour_m(context, hand, take.grasp_m, take.tower_above_m, Load::carrying),
                0.6);
  times.arrive_s = timeline.end_s();

  const double slow = style.assemble_slowness / style.speed_factor;
  HandPose down = carried;
  down.palm_m = take.tower_work_m;
  down.pitch_rad = -0.5;
  timeline.move(Action::assemble, down, (cube ? 0.4 : 0.3) * slow);
  times.place_s = timeline.end_s();
  const int moves = cube ? context.random.uniform_int(2, 4) : context.random.uniform_int(2, 5);
  append_fine_motion(context, timeline, take.tower_work_m,
                     style.assemble_jitter_m * (cube ? 1.0 : 0.6), moves, 0.24 * slow);
  HandPose released = timeline.end_pose();
  released.palm_m = take.tower_work_m + cv::Vec3d(0.0, -0.005, 0.02);
  released.palm_m[2] = std::min(released.palm_m[2], palm_ceiling_z(context.layout));
  released.grasp = 0.25;
  released.pitch_rad = -0.3;
  timeline.move(Action::assemble, released, 0.3 * slow);
  times.done_s = timeline.end_s();
  return times;
}

}  // namespace handgrid::sim
