// Idle motion: return to rest, hovering, drift and the occasional pull back off the desk.
#include "simulator/motion/idle_motion.hpp"

#include "simulator/motion/hand_targets.hpp"
#include "simulator/motion/transport.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::sim {
namespace {

constexpr double kRestWidth_m = 0.06;      // a loose target: nothing to grasp at rest
constexpr double kAtRestRadius_m = 0.05;   // closer than this counts as already resting
constexpr double kShortestWait_s = 0.25;   // below this the hand simply stays put
constexpr double kShortestWander_s = 0.6;  // a drift any quicker would look like a twitch
constexpr double kLeaveNeedsWait_s = 3.5;  // time a pull back off the desk needs
// How far behind the volume's front face a pulled-back hand goes.
constexpr double kLeaveDepthMin_m = 0.03;
constexpr double kLeaveDepthMax_m = 0.09;

bool at_rest(const MotionContext& context, Hand hand, const HandTimeline& timeline) {
  return cv::norm(timeline.end_pose().palm_m - rest_pose(context, hand).palm_m) < kAtRestRadius_m;
}

double move_duration_s(const MotionContext& context, Hand hand, const cv::Vec3d& from,
                       const cv::Vec3d& to) {
  return transport_duration_s(context, from, to,
                              transport_detour_m(context, hand, from, to, Load::empty),
                              kRestWidth_m, 1.0);
}

void transport_idle(const MotionContext& context, Hand hand, const HandPose& to, double duration_s,
                    HandTimeline& timeline) {
  const cv::Vec3d from = timeline.end_pose().palm_m;
  timeline.move(Action::idle, to, duration_s,
                transport_detour_m(context, hand, from, to.palm_m, Load::empty), 0.8);
}

// Slow wander around anchor until until_s, the hand shape relaxing toward relaxed.
void drift(const MotionContext& context, const HandPose& anchor, double until_s,
           HandTimeline& timeline) {
  const double sd = context.style.idle_drift_m;
  while (until_s - timeline.end_s() > 1e-9) {
    const double left_s = until_s - timeline.end_s();
    double duration_s = context.random.uniform(0.8, 2.4);
    // Never leave a sliver shorter than a normal wander at the end.
    if (left_s < duration_s + 0.8) duration_s = left_s;
    if (duration_s < kShortestWander_s) {
      timeline.hold(Action::idle, duration_s);
      return;
    }
    HandPose to = anchor;
    to.palm_m += cv::Vec3d(context.random.bounded_normal(0.0, sd, 2.0),
                           context.random.bounded_normal(0.0, sd, 2.0),
                           std::abs(context.random.bounded_normal(0.0, sd * 0.5, 2.0)));
    to.grasp = std::clamp(anchor.grasp + context.random.normal(0.0, 0.04), 0.0, 1.0);
    to.yaw_rad += context.random.normal(0.0, 0.05);
    timeline.move(Action::idle, to, duration_s);
  }
}

void pull_back_off_desk(const MotionContext& context, Hand hand, double until_s,
                        HandTimeline& timeline) {
  const HandPose rest = rest_pose(context, hand);
  HandPose away = rest;
  away.palm_m[1] =
      context.layout.volume.min_m[1] - context.random.uniform(kLeaveDepthMin_m, kLeaveDepthMax_m);
  away.palm_m[2] += context.random.uniform(0.02, 0.06);
  away.grasp = 0.5;
  away.pitch_rad = 0.0;
  const double out_s = 1.4 * move_duration_s(context, hand, rest.palm_m, away.palm_m);
  const double back_s = out_s * context.random.uniform(0.9, 1.2);
  const double stay_s = context.random.uniform(0.6, 1.6);
  transport_idle(context, hand, away, out_s, timeline);
  drift(context, away, timeline.end_s() + stay_s, timeline);
  transport_idle(context, hand, rest, back_s, timeline);
  drift(context, rest, until_s, timeline);
}

}  // namespace

cv::Vec3d idle_end_estimate_m(const MotionContext& context, Hand hand, double until_s,
                              const HandTimeline& timeline) {
  const double wait_s = until_s - timeline.end_s();
  if (wait_s > context.style.return_to_rest_gap_s) return rest_pose(context, hand).palm_m;
  return timeline.end_pose().palm_m;
}

void fill_idle(const MotionContext& context, Hand hand, double until_s, HandTimeline& timeline) {
  const double wait_s = until_s - timeline.end_s();
  if (wait_s <= 0.0) return;
  if (wait_s < kShortestWait_s) {
    timeline.hold(Action::idle, wait_s);
    return;
  }
  const HandPose rest = rest_pose(context, hand);
  HandPose anchor = timeline.end_pose();
  if (wait_s > context.style.return_to_rest_gap_s && !at_rest(context, hand, timeline)) {
    const double back_s = move_duration_s(context, hand, anchor.palm_m, rest.palm_m);
    if (back_s < wait_s - kShortestWait_s) {
      transport_idle(context, hand, rest, back_s, timeline);
      anchor = rest;
    }
  } else if (!at_rest(context, hand, timeline)) {
    // Hovering: the hand eases off what it was doing, rising a little and relaxing.
    anchor.palm_m[2] = std::min(anchor.palm_m[2] + 0.015, palm_ceiling_z(context.layout));
    anchor.grasp = 0.3;
    anchor.pitch_rad = -0.25;
  } else {
    anchor = rest;
  }
  const double left_s = until_s - timeline.end_s();
  if (anchor.palm_m == rest.palm_m && left_s > kLeaveNeedsWait_s &&
      context.random.chance(context.style.leave_volume_probability)) {
    pull_back_off_desk(context, hand, until_s, timeline);
    return;
  }
  drift(context, anchor, until_s, timeline);
}

}  // namespace handgrid::sim
