// Sampling the planned hand motion into frames, tower by tower.
#include "simulator/motion/worker_motion.hpp"

#include "simulator/motion/hand_targets.hpp"
#include "simulator/motion/motion_context.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::sim {
namespace {

// The desk: tremor on a hand resting low must not push the palm through it.
constexpr double kLowestPalm_m = 0.02;

HandPose initial_rest(const WorkbenchLayout& layout, const SubjectStyle& style,
                      RandomSource& random, Hand hand) {
  return rest_pose({layout, style, random}, hand);
}

}  // namespace

WorkerMotion::WorkerMotion(const WorkbenchLayout& layout, const SubjectStyle& style, double fps,
                           std::uint64_t seed)
    : layout_(layout),
      style_(style),
      fps_(fps),
      random_(seed),
      left_tremor_(style.tremor_m, random_),
      right_tremor_(style.tremor_m, random_),
      left_(initial_rest(layout_, style_, random_, Hand::left), 0.0),
      right_(initial_rest(layout_, style_, random_, Hand::right), 0.0) {}

void WorkerMotion::start_next_tower() {
  const MotionContext context{layout_, style_, random_};
  const double start_s = tower_index_ < 0 ? 0.0 : events_.end_s;
  left_.forget_before(start_s);
  right_.forget_before(start_s);
  plan_ = plan_tower(layout_.cubes_per_tower, style_, random_);
  events_ = choreograph_tower(context, plan_, start_s, left_, right_);
  ++tower_index_;
}

HandState WorkerMotion::hand_state(const HandTimeline& timeline, const Tremor& tremor,
                                   double t_s) const {
  const HandPose pose = timeline.pose_at(t_s);
  HandState state;
  state.present = true;
  state.palm_m = pose.palm_m + tremor.at(t_s);
  state.palm_m[2] = std::max(state.palm_m[2], kLowestPalm_m);
  state.grasp = std::clamp(pose.grasp, 0.0, 1.0);
  state.pinch = std::clamp(pose.pinch, 0.0, 1.0);
  state.yaw_rad = pose.yaw_rad;
  state.pitch_rad = pose.pitch_rad;
  return state;
}

WorkerFrame WorkerMotion::next_frame() {
  const double t_s = static_cast<double>(frame_index_) / fps_;
  while (tower_index_ < 0 || t_s >= events_.end_s) start_next_tower();

  WorkerFrame frame;
  frame.t_us = std::llround(static_cast<double>(frame_index_) * 1e6 / fps_);
  frame.left = hand_state(left_, left_tremor_, t_s);
  frame.right = hand_state(right_, right_tremor_, t_s);
  frame.left_action = left_.action_at(t_s);
  frame.right_action = right_.action_at(t_s);
  for (std::size_t cube = 0; cube < events_.cube_place_s.size(); ++cube) {
    if (events_.cube_place_s[cube] <= t_s) {
      ++frame.tower_cubes;
    } else if (events_.cube_pick_s[cube] <= t_s) {
      frame.cube_in_hand = 1;
    }
  }
  ++frame_index_;
  return frame;
}

std::vector<WorkerFrame> simulate_worker(const WorkbenchLayout& layout, const SubjectStyle& style,
                                         int towers, double fps, std::uint64_t seed) {
  WorkerMotion motion(layout, style, fps, seed);
  std::vector<WorkerFrame> frames;
  for (;;) {
    WorkerFrame frame = motion.next_frame();
    if (motion.tower_index() >= towers) break;
    frames.push_back(frame);
  }
  return frames;
}

std::vector<WorkerFrame> simulate_worker_for(const WorkbenchLayout& layout,
                                             const SubjectStyle& style, double seconds, double fps,
                                             std::uint64_t seed) {
  WorkerMotion motion(layout, style, fps, seed);
  const auto count = static_cast<std::size_t>(std::max(0.0, std::round(seconds * fps)));
  std::vector<WorkerFrame> frames;
  frames.reserve(count);
  while (frames.size() < count) frames.push_back(motion.next_frame());
  return frames;
}

std::vector<std::vector<WorkerFrame>> simulate_tower_sequences(const WorkbenchLayout& layout,
                                                               const SubjectStyle& style,
                                                               int towers, double fps,
                                                               std::uint64_t seed) {
  WorkerMotion motion(layout, style, fps, seed);
  std::vector<std::vector<WorkerFrame>> sequences;
  std::int64_t tower_start_us = 0;
  for (;;) {
    WorkerFrame frame = motion.next_frame();
    if (motion.tower_index() >= towers) break;
    if (static_cast<int>(sequences.size()) <= motion.tower_index()) {
      sequences.emplace_back();
      tower_start_us = frame.t_us;
    }
    frame.t_us -= tower_start_us;
    sequences.back().push_back(frame);
  }
  return sequences;
}

}  // namespace handgrid::sim
