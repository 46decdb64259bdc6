#include "formats/track_file.hpp"

#include "tests/formats/format_test_support.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace handgrid::formats {
namespace {

using test::file_text;
using test::format_error_of;
using test::ScratchDir;

constexpr std::string_view kHeader =
    "frame,t_us,left_valid,left_x,left_y,left_z,right_valid,right_x,right_y,right_z\n";

TEST(FormatsTrackFile, RoundTrips) {
  const ScratchDir dir;
  std::vector<TrackRow> rows(2);
  rows[0] = {0, 0, true, cv::Vec3d(0.4, 0.1, 0.05), false, cv::Vec3d(0, 0, 0)};
  rows[1] = {1, 16667, true, cv::Vec3d(0.412345, 0.1, -0.01), true, cv::Vec3d(1.2, 0.3, 0.2)};
  write_track(dir / "track.csv", rows);
  const std::vector<TrackRow> read = read_track(dir / "track.csv");
  ASSERT_EQ(read.size(), 2u);
  EXPECT_TRUE(read[0].left_valid);
  EXPECT_FALSE(read[0].right_valid);
  EXPECT_EQ(read[1].frame, 1);
  EXPECT_EQ(read[1].t_us, 16667);
  EXPECT_EQ(read[1].left_m, cv::Vec3d(0.412345, 0.1, -0.01));
  EXPECT_EQ(read[1].right_m, cv::Vec3d(1.2, 0.3, 0.2));
}

TEST(FormatsTrackFile, WritesEmptyFieldsForALostHandWithoutPosition) {
  const ScratchDir dir;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  write_track(dir / "track.csv",
              {{0, 0, true, cv::Vec3d(0.5, 0, 0.1), false, cv::Vec3d(nan, nan, nan)}});
  EXPECT_EQ(file_text(dir / "track.csv"),
            std::string(kHeader) + "0,0,1,0.500000,0.000000,0.100000,0,,,\n");
  EXPECT_EQ(read_track(dir / "track.csv")[0].right_m, cv::Vec3d(0, 0, 0));
}

TEST(FormatsTrackFile, RefusesToWriteANonFiniteValidHand) {
  const ScratchDir dir;
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(write_track(dir / "track.csv", {{0, 0, true, cv::Vec3d(inf, 0, 0), false, {}}}),
               std::invalid_argument);
}

TEST(FormatsTrackFile, AcceptsFurtherColumns) {
  const ScratchDir dir;
  const auto file = dir.write("track.csv",
                              "frame,t_us,left_valid,left_x,left_y,left_z,right_valid,right_x,"
                              "right_y,right_z,left_vx,left_confidence\r\n"
                              "0,0,1,0.5,0,0.1,0,0,0,0,0.01,0.9\r\n");
  const std::vector<TrackRow> rows = read_track(file);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].left_m, cv::Vec3d(0.5, 0, 0.1));
}

TEST(FormatsTrackFile, RejectsValidFlagOtherThanZeroOrOne) {
  const ScratchDir dir;
  const auto file = dir.write("track.csv", std::string(kHeader) + "0,0,2,0.5,0,0.1,0,0,0,0\n");
  EXPECT_EQ(format_error_of([&] { read_track(file); }),
            file.string() + ":2: left_valid '2' is not a flag (expected 0 or 1)");
}

TEST(FormatsTrackFile, RejectsWordAsValidFlag) {
  const ScratchDir dir;
  const auto file = dir.write("track.csv", std::string(kHeader) +
                                               "0,0,1,0.5,0,0.1,0,0,0,0\n"
                                               "1,16667,1,0.5,0,0.1,true,0,0,0\n");
  EXPECT_EQ(format_error_of([&] { read_track(file); }),
            file.string() + ":3: right_valid 'true' is not a flag (expected 0 or 1)");
}

TEST(FormatsTrackFile, RejectsEmptyPositionOfAValidHand) {
  const ScratchDir dir;
  const auto file = dir.write("track.csv", std::string(kHeader) + "0,0,1,,,,0,,,\n");
  EXPECT_EQ(format_error_of([&] { read_track(file); }),
            file.string() + ":2: left_x is empty (expected metres)");
}

TEST(FormatsTrackFile, RejectsInfinity) {
  const ScratchDir dir;
  const auto file = dir.write("track.csv", std::string(kHeader) + "0,0,1,0.5,inf,0.1,0,0,0,0\n");
  EXPECT_EQ(format_error_of([&] { read_track(file); }),
            file.string() + ":2: left_y 'inf' is not a finite number (expected metres)");
}

TEST(FormatsTrackFile, RejectsMissingColumns) {
  const ScratchDir dir;
  const auto file = dir.write("track.csv", std::string(kHeader) + "0,0,1,0.5,0,0.1,0,0,0\n");
  EXPECT_EQ(format_error_of([&] { read_track(file); }),
            file.string() + ":2: 9 fields (expected 10, as in the header)");
}

TEST(FormatsTrackFile, RejectsFramesGoingBack) {
  const ScratchDir dir;
  const auto file = dir.write("track.csv", std::string(kHeader) +
                                               "4,0,0,0,0,0,0,0,0,0\n"
                                               "3,16667,0,0,0,0,0,0,0,0\n");
  EXPECT_EQ(
      format_error_of([&] { read_track(file); }),
      file.string() + ":3: frame 3 is not after 4 on line 2 (expected increasing frame indices)");
}

}  // namespace
}  // namespace handgrid::formats
