// The simulated worker's labels follow the task: checked against the independent grammar reading
// for many subjects and seeds, and against what was planned.
#include "simulator/motion/worker_motion.hpp"
#include "tests/simulator/motion/motion_test_support.hpp"
#include "tests/simulator/motion/task_grammar_checker.hpp"

#include <gtest/gtest.h>

#include <set>

namespace handgrid::sim::testing {
namespace {

constexpr int kSubjects = 16;
constexpr int kTowers = 3;

TEST(MotionGrammar, LabelsFollowTheTaskGrammarForManySubjects) {
  for (int subject = 1; subject <= kSubjects; ++subject) {
    const SimulatedRun run = simulate_run(sample_subject(11, subject), kTowers, 100 + subject);
    const GrammarReport report =
        check_task_grammar(left_labels(run.frames), right_labels(run.frames));
    ASSERT_TRUE(report.violations.empty())
        << "subject " << subject << ": " << report.violations.front();
    EXPECT_EQ(report.towers, kTowers) << "subject " << subject;

    std::vector<int> planned;
    for (const TowerPlan& plan : run.plans) {
      planned.insert(planned.end(), plan.joint_bolts.begin(), plan.joint_bolts.end());
    }
    EXPECT_EQ(report.bolts_per_joint, planned) << "subject " << subject;
  }
}

TEST(MotionGrammar, LeftHandNeverTakesCubes) {
  for (int subject = 1; subject <= kSubjects; ++subject) {
    const SimulatedRun run = simulate_run(sample_subject(12, subject), 2, subject);
    for (const WorkerFrame& frame : run.frames) {
      ASSERT_NE(frame.left_action, Action::reach_cube);
      ASSERT_NE(frame.left_action, Action::grasp_cube);
      ASSERT_NE(frame.left_action, Action::retract_cube);
    }
  }
}

TEST(MotionGrammar, RightHandTakesBoltsForSubjectsWhoDoSo) {
  SubjectStyle style = sample_subject(13, 1);
  style.right_bolt_probability = 0.4;
  const SimulatedRun run = simulate_run(style, 2, 5);
  int right_bolt_frames = 0;
  for (const WorkerFrame& frame : run.frames) {
    right_bolt_frames += frame.right_action == Action::grasp_bolt;
  }
  EXPECT_GT(right_bolt_frames, 0);
  style.right_bolt_probability = 0.0;
  for (const WorkerFrame& frame : simulate_run(style, 2, 5).frames) {
    ASSERT_NE(frame.right_action, Action::grasp_bolt);
  }
}

TEST(MotionGrammar, HoleSequencesVaryBetweenTowers) {
  const SimulatedRun run = simulate_run(sample_subject(14, 3), 4, 9);
  std::set<std::vector<int>> sequences;
  for (const TowerPlan& plan : run.plans) {
    EXPECT_EQ(plan.joint_bolts.size(), 5u);
    sequences.insert(plan.joint_bolts);
  }
  EXPECT_GT(sequences.size(), 1u);
}

TEST(MotionGrammar, TowerStateFollowsTheCubes) {
  const SimulatedRun run = simulate_run(sample_subject(15, 2), 2, 21);
  int previous_cubes = 0;
  int previous_tower = 0;
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    const WorkerFrame& frame = run.frames[i];
    if (run.tower_of_frame[i] != previous_tower) {
      EXPECT_EQ(previous_cubes, 6);
      previous_cubes = 0;
      previous_tower = run.tower_of_frame[i];
    }
    ASSERT_GE(frame.tower_cubes, previous_cubes);
    ASSERT_LE(frame.tower_cubes, previous_cubes + 1);
    if (frame.tower_cubes > previous_cubes) {
      EXPECT_EQ(frame.right_action, Action::assemble);
    }
    if (frame.cube_in_hand == 1) {
      ASSERT_TRUE(frame.right_action == Action::grasp_cube ||
                  frame.right_action == Action::retract_cube ||
                  frame.right_action == Action::assemble)
          << "frame " << i;
    }
    if (frame.right_action == Action::retract_cube) {
      ASSERT_EQ(frame.cube_in_hand, 1);
    }
    previous_cubes = frame.tower_cubes;
  }
  EXPECT_EQ(previous_cubes, 6);
}

TEST(MotionGrammar, RecordingOfFixedLengthRestartsTowers) {
  const SubjectStyle style = sample_subject(16, 4);
  const std::vector<WorkerFrame> frames =
      simulate_worker_for(WorkbenchLayout{}, style, 200.0, kTestFps, 3);
  ASSERT_EQ(frames.size(), 12000u);
  int completed_towers = 0;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    ASSERT_GT(frames[i].t_us, frames[i - 1].t_us);
    if (frames[i].tower_cubes < frames[i - 1].tower_cubes) ++completed_towers;
  }
  EXPECT_GE(completed_towers, 1);
}

}  // namespace
}  // namespace handgrid::sim::testing
