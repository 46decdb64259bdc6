// The generated dataset is a valid handgrid-trajectories/1 directory that reads back as written.
#include "simulator/motion/trajectory_dataset_writer.hpp"

#include "formats/trajectory_dataset.hpp"
#include "tests/simulator/motion/task_grammar_checker.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <set>

namespace handgrid::sim {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("handgrid_motion_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(MotionTrajectoryDataset, WritesSubjectsAndTowersThatReadBackWithTheSameLabels) {
  const auto dir = fresh_dir("dataset");
  std::vector<std::pair<int, int>> progress;
  write_trajectory_dataset(dir, 2, 2, 42,
                           [&](int done, int total) { progress.emplace_back(done, total); });
  EXPECT_EQ(progress, (std::vector<std::pair<int, int>>{{1, 4}, {2, 4}, {3, 4}, {4, 4}}));

  const auto dataset = formats::TrajectoryDataset::open(dir);
  EXPECT_EQ(dataset.info().fps, 60);
  std::set<std::string> zone_names;
  for (const formats::Zone& zone : dataset.info().zones) zone_names.insert(zone.name);
  EXPECT_EQ(zone_names, (std::set<std::string>{"cube_vendor", "bolt_box", "tower"}));
  EXPECT_EQ(dataset.subjects(), (std::vector<std::string>{"s01", "s02"}));
  ASSERT_EQ(dataset.files().size(), 4u);

  for (int subject = 1; subject <= 2; ++subject) {
    for (const formats::TrajectorySequence& expected : subject_trajectories(subject, 2, 42)) {
      const auto read = dataset.read(expected.subject + "_" + expected.sequence + ".csv");
      ASSERT_EQ(read.samples.size(), expected.samples.size());
      std::vector<Action> left;
      std::vector<Action> right;
      for (std::size_t i = 0; i < read.samples.size(); ++i) {
        const auto& a = read.samples[i];
        const auto& b = expected.samples[i];
        ASSERT_EQ(a.t_us, b.t_us);
        ASSERT_EQ(a.left_action, b.left_action);
        ASSERT_EQ(a.right_action, b.right_action);
        ASSERT_LT(cv::norm(a.left_m - b.left_m), 1e-5);
        ASSERT_LT(cv::norm(a.right_m - b.right_m), 1e-5);
        left.push_back(a.left_action);
        right.push_back(a.right_action);
      }
      EXPECT_EQ(read.samples.front().t_us, 0);
      const auto report = testing::check_task_grammar(left, right);
      EXPECT_TRUE(report.violations.empty());
      EXPECT_EQ(report.towers, 1);
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace handgrid::sim
