// Test runs of the worker motion stream.
#include "tests/simulator/motion/motion_test_support.hpp"

#include "simulator/motion/worker_motion.hpp"

namespace handgrid::sim::testing {

SimulatedRun simulate_run(const SubjectStyle& style, int towers, std::uint64_t seed) {
  WorkerMotion motion(WorkbenchLayout{}, style, kTestFps, seed);
  SimulatedRun run;
  for (;;) {
    const WorkerFrame frame = motion.next_frame();
    if (motion.tower_index() >= towers) break;
    if (static_cast<int>(run.plans.size()) <= motion.tower_index()) {
      run.plans.push_back(motion.tower_plan());
      run.tower_durations_s.push_back(motion.tower_events().end_s - motion.tower_events().start_s);
    }
    run.frames.push_back(frame);
    run.tower_of_frame.push_back(motion.tower_index());
  }
  return run;
}

std::vector<Action> left_labels(const std::vector<WorkerFrame>& frames) {
  std::vector<Action> labels;
  for (const WorkerFrame& frame : frames) labels.push_back(frame.left_action);
  return labels;
}

std::vector<Action> right_labels(const std::vector<WorkerFrame>& frames) {
  std::vector<Action> labels;
  for (const WorkerFrame& frame : frames) labels.push_back(frame.right_action);
  return labels;
}

bool inside(const Box& box, const cv::Vec3d& p, double tolerance_m) {
  for (int i = 0; i < 3; ++i) {
    if (p[i] < box.min_m[i] - tolerance_m || p[i] > box.max_m[i] + tolerance_m) return false;
  }
  return true;
}

}  // namespace handgrid::sim::testing
