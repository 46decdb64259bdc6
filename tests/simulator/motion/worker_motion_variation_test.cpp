// Determinism for a seed, and the differences between subjects: pace, and plausible tower times.
#include "simulator/motion/worker_motion.hpp"
#include "tests/simulator/motion/motion_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>

namespace handgrid::sim::testing {
namespace {

bool same_hand(const HandState& a, const HandState& b) {
  return a.present == b.present && a.palm_m == b.palm_m && a.grasp == b.grasp &&
         a.pinch == b.pinch && a.yaw_rad == b.yaw_rad && a.pitch_rad == b.pitch_rad;
}

bool same_frame(const WorkerFrame& a, const WorkerFrame& b) {
  return a.t_us == b.t_us && same_hand(a.left, b.left) && same_hand(a.right, b.right) &&
         a.left_action == b.left_action && a.right_action == b.right_action &&
         a.tower_cubes == b.tower_cubes && a.cube_in_hand == b.cube_in_hand;
}

TEST(MotionVariation, SameSeedSameFramesDifferentSeedDifferentFrames) {
  const WorkbenchLayout layout;
  const SubjectStyle style = sample_subject(31, 2);
  const auto a = simulate_worker(layout, style, 1, kTestFps, 77);
  const auto b = simulate_worker(layout, style, 1, kTestFps, 77);
  const auto c = simulate_worker(layout, style, 1, kTestFps, 78);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(same_frame(a[i], b[i])) << i;
  const std::size_t n = std::min(a.size(), c.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < n; ++i) differing += !same_frame(a[i], c[i]);
  EXPECT_GT(differing, n / 2);
}

TEST(MotionVariation, SubjectsAreReproducibleAndDiffer) {
  const SubjectStyle a = sample_subject(5, 1);
  const SubjectStyle b = sample_subject(5, 1);
  const SubjectStyle c = sample_subject(5, 2);
  EXPECT_EQ(a.speed_factor, b.speed_factor);
  EXPECT_EQ(a.left_rest_offset_m, b.left_rest_offset_m);
  EXPECT_NE(a.speed_factor, c.speed_factor);
  for (int i = 1; i <= 50; ++i) {
    const SubjectStyle s = sample_subject(5, i);
    EXPECT_GE(s.speed_factor, 0.7);
    EXPECT_LE(s.speed_factor, 1.4);
  }
}

TEST(MotionVariation, TowerSequencesAreTheSameMotionSplitPerTower) {
  const WorkbenchLayout layout;
  const SubjectStyle style = sample_subject(32, 3);
  const auto whole = simulate_worker(layout, style, 2, kTestFps, 8);
  const auto towers = simulate_tower_sequences(layout, style, 2, kTestFps, 8);
  ASSERT_EQ(towers.size(), 2u);
  ASSERT_EQ(towers[0].size() + towers[1].size(), whole.size());
  EXPECT_EQ(towers[1].front().t_us, 0);
  for (std::size_t i = 0; i < towers[1].size(); ++i) {
    WorkerFrame expected = whole[towers[0].size() + i];
    expected.t_us = towers[1][i].t_us;
    ASSERT_TRUE(same_frame(expected, towers[1][i])) << i;
  }
}

double mean_tower_duration_s(const SubjectStyle& style, int runs) {
  double total_s = 0.0;
  int towers = 0;
  for (int seed = 1; seed <= runs; ++seed) {
    for (double d : simulate_run(style, 2, 900 + seed).tower_durations_s) {
      total_s += d;
      ++towers;
    }
  }
  return total_s / towers;
}

TEST(MotionVariation, FasterSubjectsBuildFaster) {
  SubjectStyle slow = sample_subject(33, 1);
  SubjectStyle fast = slow;
  slow.speed_factor = 0.75;
  fast.speed_factor = 1.35;
  const double slow_s = mean_tower_duration_s(slow, 4);
  const double fast_s = mean_tower_duration_s(fast, 4);
  EXPECT_GT(slow_s, 1.3 * fast_s) << "slow " << slow_s << " s, fast " << fast_s << " s";
}

TEST(MotionVariation, TowerDurationsAndLabelShareArePlausible) {
  std::vector<double> durations_s;
  std::map<Action, long> left_frames;
  std::map<Action, long> right_frames;
  long frames = 0;
  for (int subject = 1; subject <= 20; ++subject) {
    const SimulatedRun run = simulate_run(sample_subject(34, subject), 3, subject);
    durations_s.insert(durations_s.end(), run.tower_durations_s.begin(),
                       run.tower_durations_s.end());
    for (const WorkerFrame& frame : run.frames) {
      ++left_frames[frame.left_action];
      ++right_frames[frame.right_action];
      ++frames;
    }
  }
  std::sort(durations_s.begin(), durations_s.end());
  const double median_s = durations_s[durations_s.size() / 2];
  std::cout << "tower duration: min " << durations_s.front() << " s, median " << median_s
            << " s, max " << durations_s.back() << " s\n";
  for (Action action : kAllActions) {
    std::cout << action_name(action) << ": left " << 100.0 * left_frames[action] / frames
              << " %, right " << 100.0 * right_frames[action] / frames << " %\n";
  }
  // The paper's video: a tower takes roughly 40–90 s.
  EXPECT_GT(median_s, 40.0);
  EXPECT_LT(median_s, 90.0);
  EXPECT_GT(durations_s.front(), 25.0);
  EXPECT_LT(durations_s.back(), 140.0);
  // Every action occurs; the left hand, which takes most bolts, is the busier one, and neither
  // idles most of the time away.
  for (Action action : kAllActions) {
    EXPECT_GT(right_frames[action], 0) << action_name(action);
  }
  EXPECT_LT(left_frames[Action::idle], right_frames[Action::idle]);
  EXPECT_LT(left_frames[Action::idle], frames / 2);
  EXPECT_LT(right_frames[Action::idle], frames * 2 / 3);
}

}  // namespace
}  // namespace handgrid::sim::testing
