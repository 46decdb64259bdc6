#include "formats/trajectory_dataset.hpp"

#include "tests/formats/format_test_support.hpp"

#include <gtest/gtest.h>

namespace handgrid::formats {
namespace {

using test::format_error_of;
using test::ScratchDir;

constexpr std::string_view kDatasetYaml =
    "format: handgrid-trajectories/1\n"
    "fps: 60\n"
    "zones:\n"
    "  - {name: cube_vendor, min: [1.0, 0.0, 0.0], max: [1.3, 0.3, 0.15]}\n"
    "  - {name: bolt_box,    min: [0.3, 0.0, 0.0], max: [0.5, 0.2, 0.1]}\n"
    "  - {name: tower,       min: [0.7, 0.1, 0.0], max: [0.9, 0.3, 0.3]}\n";

constexpr std::string_view kCsvHeader =
    "t_us,left_x,left_y,left_z,right_x,right_y,right_z,left_action,right_action\n";

TrajectoryDatasetInfo example_info() {
  TrajectoryDatasetInfo info;
  info.fps = 30;
  info.zones = {{"cube_vendor", {1.0, 0.0, 0.0}, {1.3, 0.3, 0.15}},
                {"tower", {0.7, -0.1, 0.0}, {0.9, 0.1 + 0.2, 0.3}}};
  return info;
}

TrajectorySequence example_sequence(std::string subject, std::string sequence) {
  TrajectorySequence result{std::move(subject), std::move(sequence), {}};
  result.samples.push_back(
      {0, {0.5, 0.1, 0.05}, {1.1, 0.2, 0.05}, Action::idle, Action::reach_cube});
  result.samples.push_back(
      {33333, {0.512345, 0.1, 0.06}, {1.15, 0.25, 0.04}, Action::reach_bolt, Action::grasp_cube});
  return result;
}

TEST(FormatsTrajectoryDataset, RoundTrips) {
  const ScratchDir dir;
  write_dataset_yaml(dir.path(), example_info());
  write_trajectory(dir.path(), example_sequence("s2", "tower_01"));
  write_trajectory(dir.path(), example_sequence("s1", "tower_02"));
  write_trajectory(dir.path(), example_sequence("s1", "tower_01"));
  dir.write("README.md", "not a sequence\n");

  const TrajectoryDataset dataset = TrajectoryDataset::open(dir.path());
  EXPECT_EQ(dataset.info().fps, 30);
  ASSERT_EQ(dataset.info().zones.size(), 2u);
  EXPECT_EQ(dataset.info().zones[1].name, "tower");
  EXPECT_EQ(dataset.info().zones[1].min_m, cv::Vec3d(0.7, -0.1, 0.0));
  EXPECT_EQ(dataset.info().zones[1].max_m, cv::Vec3d(0.9, 0.1 + 0.2, 0.3));
  ASSERT_EQ(dataset.files().size(), 3u);
  EXPECT_EQ(dataset.files()[0].filename(), "s1_tower_01.csv");
  EXPECT_EQ(dataset.files()[2].filename(), "s2_tower_01.csv");
  EXPECT_EQ(dataset.subjects(), (std::vector<std::string>{"s1", "s2"}));

  const TrajectorySequence read = dataset.read(dataset.files()[1]);
  EXPECT_EQ(read.subject, "s1");
  EXPECT_EQ(read.sequence, "tower_02");
  ASSERT_EQ(read.samples.size(), 2u);
  EXPECT_EQ(read.samples[1].t_us, 33333);
  EXPECT_EQ(read.samples[1].left_m, cv::Vec3d(0.512345, 0.1, 0.06));
  EXPECT_EQ(read.samples[1].right_m, cv::Vec3d(1.15, 0.25, 0.04));
  EXPECT_EQ(read.samples[1].left_action, Action::reach_bolt);
  EXPECT_EQ(read.samples[1].right_action, Action::grasp_cube);
  EXPECT_EQ(dataset.read("s2_tower_01.csv").subject, "s2");
}

TEST(FormatsTrajectoryDataset, ReadsTheDocumentedLayout) {
  const ScratchDir dir;
  dir.write("dataset.yaml", kDatasetYaml);
  dir.write("p07_a.csv", std::string(kCsvHeader) + "0,0.5,0.1,0.05,1.1,0.2,0.05,idle,assemble\r\n");
  const TrajectoryDataset dataset = TrajectoryDataset::open(dir.path());
  EXPECT_EQ(dataset.info().fps, 60);
  ASSERT_EQ(dataset.info().zones.size(), 3u);
  EXPECT_EQ(dataset.info().zones[1].name, "bolt_box");
  EXPECT_EQ(dataset.info().zones[1].max_m, cv::Vec3d(0.5, 0.2, 0.1));
  const TrajectorySequence sequence = dataset.read(dataset.files().at(0));
  EXPECT_EQ(sequence.subject, "p07");
  EXPECT_EQ(sequence.sequence, "a");
  ASSERT_EQ(sequence.samples.size(), 1u);
  EXPECT_EQ(sequence.samples[0].right_action, Action::assemble);
}

TEST(FormatsTrajectoryDataset, RejectsFormatMismatch) {
  const ScratchDir dir;
  dir.write("dataset.yaml", "format: handgrid-recording/1\nfps: 60\nzones: []\n");
  EXPECT_EQ(format_error_of([&] { TrajectoryDataset::open(dir.path()); }),
            (dir / "dataset.yaml").string() +
                ":1: format 'handgrid-recording/1' is not supported (expected "
                "handgrid-trajectories/1)");
}

TEST(FormatsTrajectoryDataset, RejectsMissingDatasetYaml) {
  const ScratchDir dir;
  EXPECT_EQ(format_error_of([&] { TrajectoryDataset::open(dir.path()); }),
            (dir / "dataset.yaml").string() +
                ": does not exist (expected a handgrid-trajectories/1 dataset.yaml)");
}

TEST(FormatsTrajectoryDataset, RejectsMissingZones) {
  const ScratchDir dir;
  dir.write("dataset.yaml", "format: handgrid-trajectories/1\nfps: 60\n");
  EXPECT_EQ(format_error_of([&] { TrajectoryDataset::open(dir.path()); }),
            (dir / "dataset.yaml").string() +
                ": missing key zones (expected a top-level zones: list of {name, min: [x, y, z], "
                "max: [x, y, z]})");
}

TEST(FormatsTrajectoryDataset, RejectsCsvWithoutSubject) {
  const ScratchDir dir;
  dir.write("dataset.yaml", kDatasetYaml);
  dir.write("s1_a.csv", kCsvHeader);
  dir.write("extra.csv", kCsvHeader);
  EXPECT_EQ(format_error_of([&] { TrajectoryDataset::open(dir.path()); }),
            (dir / "extra.csv").string() +
                ": is not named <subject>_<sequence>.csv (expected a subject, '_' and a sequence "
                "name)");
}

TEST(FormatsTrajectoryDataset, RejectsUnknownActionInSequence) {
  const ScratchDir dir;
  const auto file = dir.write("s1_a.csv", std::string(kCsvHeader) +
                                              "0,0.5,0.1,0.05,1.1,0.2,0.05,idle,idle\n"
                                              "16667,0.5,0.1,0.05,1.1,0.2,0.05,idle,screw\n");
  EXPECT_EQ(format_error_of([&] { read_trajectory(file); }),
            file.string() +
                ":3: right_action 'screw' is not an action (expected one of idle, reach_cube, "
                "grasp_cube, retract_cube, reach_bolt, grasp_bolt, retract_bolt, assemble)");
}

TEST(FormatsTrajectoryDataset, RejectsEmptyPositionInSequence) {
  const ScratchDir dir;
  const auto file =
      dir.write("s1_a.csv", std::string(kCsvHeader) + "0,,,,1.1,0.2,0.05,idle,idle\n");
  EXPECT_EQ(format_error_of([&] { read_trajectory(file); }),
            file.string() + ":2: left_x is empty (expected metres)");
}

TEST(FormatsTrajectoryDataset, RejectsNonMonotonicSamples) {
  const ScratchDir dir;
  const auto file = dir.write("s1_a.csv", std::string(kCsvHeader) +
                                              "16667,0.5,0.1,0.05,1.1,0.2,0.05,idle,idle\n"
                                              "0,0.5,0.1,0.05,1.1,0.2,0.05,idle,idle\n");
  EXPECT_EQ(
      format_error_of([&] { read_trajectory(file); }),
      file.string() + ":3: t_us 0 is not after 16667 on line 2 (expected monotonic sample times)");
}

TEST(FormatsTrajectoryDataset, RefusesToWriteSubjectWithUnderscore) {
  const ScratchDir dir;
  EXPECT_THROW(write_trajectory(dir.path(), example_sequence("s_1", "a")), std::invalid_argument);
}

}  // namespace
}  // namespace handgrid::formats
