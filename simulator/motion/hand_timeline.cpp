// Evaluating a hand's segment list at a time.
#include "simulator/motion/hand_timeline.hpp"

#include <algorithm>

namespace handgrid::sim {

void HandTimeline::move(Action action, const HandPose& to, double duration_s,
                        const cv::Vec3d& detour_m, double shape_lead) {
  if (duration_s <= 0.0) return;
  segments_.push_back({end_s_, end_s_ + duration_s, action, end_pose_, to, detour_m, shape_lead});
  end_s_ += duration_s;
  end_pose_ = to;
}

const HandSegment* HandTimeline::segment_at(double t_s) const {
  const auto it = std::upper_bound(segments_.begin(), segments_.end(), t_s,
                                   [](double t, const HandSegment& s) { return t < s.end_s; });
  return it == segments_.end() ? nullptr : &*it;
}

HandPose HandTimeline::pose_at(double t_s) const {
  const HandSegment* segment = segment_at(t_s);
  if (segment == nullptr) return end_pose_;
  const double tau = (t_s - segment->start_s) / (segment->end_s - segment->start_s);
  const double shape = minimum_jerk(tau / segment->shape_lead);
  const auto blend = [shape](double a, double b) { return a + (b - a) * shape; };
  HandPose pose;
  pose.palm_m = path_point({segment->from.palm_m, segment->to.palm_m, segment->detour_m}, tau);
  pose.grasp = blend(segment->from.grasp, segment->to.grasp);
  pose.pinch = blend(segment->from.pinch, segment->to.pinch);
  pose.yaw_rad = blend(segment->from.yaw_rad, segment->to.yaw_rad);
  pose.pitch_rad = blend(segment->from.pitch_rad, segment->to.pitch_rad);
  return pose;
}

Action HandTimeline::action_at(double t_s) const {
  const HandSegment* segment = segment_at(t_s);
  return segment == nullptr ? Action::idle : segment->action;
}

void HandTimeline::forget_before(double t_s) {
  while (!segments_.empty() && segments_.front().end_s < t_s) segments_.pop_front();
}

}  // namespace handgrid::sim
