// The simulated worker: tower after tower of the paper's task, sampled as WorkerFrames at a fixed
// rate. Deterministic for (layout, style, fps, seed): the randomness is std::mt19937_64 with the
// simulator's own distributions (random_source.hpp), so frames are bit-identical wherever the
// maths library agrees on exp/log/sin (the shipped GCC/glibc build).
//
// The tower count (tower_cubes) resets to 0 when a new tower starts, as if the finished one had
// been taken away during the pause between towers.
#pragma once

#include "simulator/motion/hand_timeline.hpp"
#include "simulator/motion/random_source.hpp"
#include "simulator/motion/subject_style.hpp"
#include "simulator/motion/task_plan.hpp"
#include "simulator/motion/tower_choreography.hpp"
#include "simulator/motion/tremor.hpp"
#include "simulator/workbench_layout.hpp"
#include "simulator/worker_frame.hpp"

#include <cstdint>
#include <vector>

namespace handgrid::sim {

// Streams frames for as long as asked; plans the next tower whenever the current one is done.
class WorkerMotion {
 public:
  WorkerMotion(const WorkbenchLayout& layout, const SubjectStyle& style, double fps,
               std::uint64_t seed);

  WorkerFrame next_frame();

  // Of the frame last returned by next_frame (0-based; −1 before the first frame).
  int tower_index() const { return tower_index_; }
  const TowerPlan& tower_plan() const { return plan_; }
  const TowerEvents& tower_events() const { return events_; }

 private:
  void start_next_tower();
  HandState hand_state(const HandTimeline& timeline, const Tremor& tremor, double t_s) const;

  WorkbenchLayout layout_;
  SubjectStyle style_;
  double fps_;
  RandomSource random_;
  Tremor left_tremor_;
  Tremor right_tremor_;
  HandTimeline left_;
  HandTimeline right_;
  TowerPlan plan_;
  TowerEvents events_;
  int tower_index_ = -1;
  std::int64_t frame_index_ = 0;
};

// Whole towers, frames back to back from t_us = 0.
std::vector<WorkerFrame> simulate_worker(const WorkbenchLayout& layout, const SubjectStyle& style,
                                         int towers, double fps, std::uint64_t seed);

// Exactly round(seconds·fps) frames; the last tower is usually cut off.
std::vector<WorkerFrame> simulate_worker_for(const WorkbenchLayout& layout,
                                             const SubjectStyle& style, double seconds, double fps,
                                             std::uint64_t seed);

// The frames of simulate_worker split per tower, each tower's t_us starting again at 0 (the
// sequences of a trajectory dataset). Each tower begins with the idle lead-in before its first
// take.
std::vector<std::vector<WorkerFrame>> simulate_tower_sequences(const WorkbenchLayout& layout,
                                                               const SubjectStyle& style,
                                                               int towers, double fps,
                                                               std::uint64_t seed);

}  // namespace handgrid::sim
