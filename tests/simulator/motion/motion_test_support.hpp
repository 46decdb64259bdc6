// Shared by the motion tests: runs of the simulated worker with what was planned for them.
#pragma once

#include "simulator/motion/subject_style.hpp"
#include "simulator/motion/task_plan.hpp"
#include "simulator/workbench_layout.hpp"
#include "simulator/worker_frame.hpp"

#include <cstdint>
#include <vector>

namespace handgrid::sim::testing {

inline constexpr double kTestFps = 60.0;

struct SimulatedRun {
  std::vector<WorkerFrame> frames;
  std::vector<int> tower_of_frame;
  std::vector<TowerPlan> plans;
  std::vector<double> tower_durations_s;
};

SimulatedRun simulate_run(const SubjectStyle& style, int towers, std::uint64_t seed);

std::vector<Action> left_labels(const std::vector<WorkerFrame>& frames);
std::vector<Action> right_labels(const std::vector<WorkerFrame>& frames);

bool inside(const Box& box, const cv::Vec3d& p, double tolerance_m = 0.0);

}  // namespace handgrid::sim::testing
