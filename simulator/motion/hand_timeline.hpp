// One hand's planned motion: back-to-back minimum-jerk segments, each with its action label, so
// position, velocity and acceleration are continuous across every boundary by construction.
#pragma once

#include "algorithms/core/action.hpp"
#include "simulator/motion/minimum_jerk.hpp"

#include <opencv2/core.hpp>

#include <deque>

namespace handgrid::sim {

struct HandPose {
  cv::Vec3d palm_m{};
  double grasp = 0.3;
  double pinch = 0.0;
  double yaw_rad = 0.0;
  double pitch_rad = -0.2;
};

struct HandSegment {
  double start_s = 0.0;
  double end_s = 0.0;
  Action action = Action::idle;
  HandPose from;
  HandPose to;
  cv::Vec3d detour_m{};
  // Fraction of the segment over which grasp, pinch, yaw and pitch reach their targets: a hand
  // pre-shapes during the first part of a reach and arrives already open.
  double shape_lead = 1.0;
};

class HandTimeline {
 public:
  HandTimeline(const HandPose& start, double start_s) : end_pose_(start), end_s_(start_s) {}

  double end_s() const { return end_s_; }
  const HandPose& end_pose() const { return end_pose_; }

  void move(Action action, const HandPose& to, double duration_s, const cv::Vec3d& detour_m = {},
            double shape_lead = 1.0);
  void hold(Action action, double duration_s) { move(action, end_pose_, duration_s); }

  // Times before the first segment read its start, after the last one the end pose (idle).
  HandPose pose_at(double t_s) const;
  Action action_at(double t_s) const;

  // Forgets segments that ended before t_s, for streaming long recordings.
  void forget_before(double t_s);

 private:
  const HandSegment* segment_at(double t_s) const;

  std::deque<HandSegment> segments_;
  HandPose end_pose_;
  double end_s_;
};

}  // namespace handgrid::sim
