// Linear motion over a few milliseconds is all the blur needs; the hands do not turn faster.
#include "simulator/render/motion_blur.hpp"

#include <algorithm>

namespace handgrid::sim {

namespace {

HandState hand_at(const HandState& now, const HandState& before, double w) {
  if (!now.present || !before.present) return now;
  HandState h = now;
  h.palm_m = now.palm_m + (now.palm_m - before.palm_m) * w;
  h.grasp = std::clamp(now.grasp + (now.grasp - before.grasp) * w, 0.0, 1.0);
  h.pinch = std::clamp(now.pinch + (now.pinch - before.pinch) * w, 0.0, 1.0);
  h.yaw_rad = now.yaw_rad + (now.yaw_rad - before.yaw_rad) * w;
  h.pitch_rad = now.pitch_rad + (now.pitch_rad - before.pitch_rad) * w;
  return h;
}

}  // namespace

WorkerFrame worker_at_offset(const WorkerFrame& frame, const WorkerFrame& previous,
                             double offset_s) {
  const double dt_s = static_cast<double>(frame.t_us - previous.t_us) * 1e-6;
  if (dt_s <= 0.0) return frame;
  const double w = offset_s / dt_s;
  WorkerFrame out = frame;
  out.t_us = frame.t_us + static_cast<std::int64_t>(offset_s * 1e6);
  out.left = hand_at(frame.left, previous.left, w);
  out.right = hand_at(frame.right, previous.right, w);
  return out;
}

std::vector<WorkerFrame> exposure_samples(const WorkerFrame& frame, const WorkerFrame* previous,
                                          double exposure_s) {
  std::vector<WorkerFrame> samples{frame};
  if (previous == nullptr || exposure_s <= 0.0 || previous->t_us >= frame.t_us) return samples;
  samples.push_back(worker_at_offset(frame, *previous, -0.5 * exposure_s));
  samples.push_back(worker_at_offset(frame, *previous, 0.5 * exposure_s));
  return samples;
}

}  // namespace handgrid::sim
