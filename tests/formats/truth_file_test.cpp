#include "formats/truth_file.hpp"

#include "tests/formats/format_test_support.hpp"

#include <gtest/gtest.h>

namespace handgrid::formats {
namespace {

using test::file_text;
using test::format_error_of;
using test::ScratchDir;

constexpr std::string_view kHeader =
    "frame,t_us,left_x,left_y,left_z,right_x,right_y,right_z,left_action,right_action\n";

TEST(FormatsTruthFile, RoundTripsWithAnAbsentHand) {
  const ScratchDir dir;
  std::vector<TruthRow> rows(2);
  rows[0] = {0, 0, cv::Vec3d(0.512345, -0.05, 0.1), std::nullopt, Action::reach_bolt, Action::idle};
  rows[1] = {1,
             16667,
             cv::Vec3d(0.6, 0.0, 0.125),
             cv::Vec3d(1.1, 0.2, 0.03),
             Action::grasp_bolt,
             Action::reach_cube};
  write_truth(dir / "truth.csv", rows);
  const std::vector<TruthRow> read = read_truth(dir / "truth.csv");
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].left_m, cv::Vec3d(0.512345, -0.05, 0.1));
  EXPECT_FALSE(read[0].right_m.has_value());
  EXPECT_EQ(read[0].left_action, Action::reach_bolt);
  EXPECT_EQ(read[1].t_us, 16667);
  EXPECT_EQ(read[1].right_m, cv::Vec3d(1.1, 0.2, 0.03));
  EXPECT_EQ(read[1].right_action, Action::reach_cube);
}

TEST(FormatsTruthFile, WritesEmptyFieldsForAnAbsentHand) {
  const ScratchDir dir;
  write_truth(dir / "truth.csv", {{3, 50000, std::nullopt, cv::Vec3d(1, 0.25, -0.000000001),
                                   Action::idle, Action::assemble}});
  EXPECT_EQ(file_text(dir / "truth.csv"),
            std::string(kHeader) + "3,50000,,,,1.000000,0.250000,0.000000,idle,assemble\n");
}

TEST(FormatsTruthFile, AcceptsFurtherColumns) {
  const ScratchDir dir;
  const auto file = dir.write(
      "truth.csv",
      "frame,t_us,left_x,left_y,left_z,right_x,right_y,right_z,left_action,right_action,source\n"
      "0,0,0.5,0,0.1,,,,idle,idle,hand-labelled\n");
  const std::vector<TruthRow> rows = read_truth(file);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].left_m, cv::Vec3d(0.5, 0, 0.1));
}

TEST(FormatsTruthFile, RejectsMissingColumn) {
  const ScratchDir dir;
  const auto file = dir.write(
      "truth.csv", "frame,t_us,left_x,left_y,left_z,right_x,right_y,right_z,left_action\n");
  EXPECT_EQ(format_error_of([&] { read_truth(file); }),
            file.string() +
                ":1: header 'frame,t_us,left_x,left_y,left_z,right_x,right_y,right_z,left_action' "
                "(expected frame,t_us,left_x,left_y,left_z,right_x,right_y,right_z,left_action,"
                "right_action, optionally followed by further columns)");
}

TEST(FormatsTruthFile, RejectsPartlyEmptyPosition) {
  const ScratchDir dir;
  const auto file = dir.write("truth.csv", std::string(kHeader) + "0,0,0.5,,0.1,,,,idle,idle\n");
  EXPECT_EQ(format_error_of([&] { read_truth(file); }),
            file.string() +
                ":2: left_y is empty but left_z is not (expected left_x, left_y, left_z all given, "
                "or all empty for an absent hand)");
}

TEST(FormatsTruthFile, RejectsNan) {
  const ScratchDir dir;
  const auto file = dir.write("truth.csv", std::string(kHeader) +
                                               "0,0,0.5,0,0.1,,,,idle,idle\n"
                                               "1,16667,0.5,0,0.1,nan,0.2,0.1,idle,idle\n");
  EXPECT_EQ(format_error_of([&] { read_truth(file); }),
            file.string() + ":3: right_x 'nan' is not a finite number (expected metres)");
}

TEST(FormatsTruthFile, RejectsNumberWithTrailingGarbage) {
  const ScratchDir dir;
  const auto file = dir.write("truth.csv", std::string(kHeader) + "0,0,1.5x,0,0.1,,,,idle,idle\n");
  EXPECT_EQ(format_error_of([&] { read_truth(file); }),
            file.string() + ":2: left_x '1.5x' is not a finite number (expected metres)");
}

TEST(FormatsTruthFile, RejectsUnknownAction) {
  const ScratchDir dir;
  const auto file = dir.write("truth.csv", std::string(kHeader) + "0,0,,,,,,,idle,take_cube\n");
  EXPECT_EQ(format_error_of([&] { read_truth(file); }),
            file.string() +
                ":2: right_action 'take_cube' is not an action (expected one of idle, reach_cube, "
                "grasp_cube, retract_cube, reach_bolt, grasp_bolt, retract_bolt, assemble)");
}

TEST(FormatsTruthFile, RejectsNonMonotonicTime) {
  const ScratchDir dir;
  const auto file = dir.write("truth.csv", std::string(kHeader) +
                                               "0,5000,,,,,,,idle,idle\n"
                                               "1,4000,,,,,,,idle,idle\n");
  EXPECT_EQ(format_error_of([&] { read_truth(file); }),
            file.string() +
                ":3: t_us 4000 is not after 5000 on line 2 (expected monotonic capture times)");
}

}  // namespace
}  // namespace handgrid::formats
