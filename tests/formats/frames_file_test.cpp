#include "formats/frames_file.hpp"

#include "tests/formats/format_test_support.hpp"

#include <gtest/gtest.h>

namespace handgrid::formats {
namespace {

using test::file_text;
using test::format_error_of;
using test::ScratchDir;

TEST(FormatsFramesFile, RoundTrips) {
  const ScratchDir dir;
  const std::vector<FrameStamp> frames = {{0, 0}, {1, 16667}, {2, 33333}};
  write_frames(dir / "frames.csv", frames);
  const std::vector<FrameStamp> read = read_frames(dir / "frames.csv");
  ASSERT_EQ(read.size(), 3u);
  EXPECT_EQ(read[2].frame, 2);
  EXPECT_EQ(read[2].t_us, 33333);
}

TEST(FormatsFramesFile, WritesTheDocumentedText) {
  const ScratchDir dir;
  write_frames(dir / "frames.csv", {{0, 0}, {1, 16667}});
  EXPECT_EQ(file_text(dir / "frames.csv"), "frame,t_us\n0,0\n1,16667\n");
}

TEST(FormatsFramesFile, AcceptsCrlfTrailingEmptyLineAndFurtherColumns) {
  const ScratchDir dir;
  const auto file =
      dir.write("frames.csv", "frame,t_us,exposure_us\r\n0,0,800\r\n1,16667,800\r\n\r\n");
  const std::vector<FrameStamp> frames = read_frames(file);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].t_us, 16667);
}

TEST(FormatsFramesFile, RejectsMissingFile) {
  const ScratchDir dir;
  EXPECT_EQ(format_error_of([&] { read_frames(dir / "frames.csv"); }),
            (dir / "frames.csv").string() +
                ": does not exist (expected a CSV file with header frame,t_us)");
}

TEST(FormatsFramesFile, RejectsEmptyFile) {
  const ScratchDir dir;
  const auto file = dir.write("frames.csv", "");
  EXPECT_EQ(format_error_of([&] { read_frames(file); }),
            file.string() + ": is empty (expected header frame,t_us)");
}

TEST(FormatsFramesFile, RejectsWrongHeader) {
  const ScratchDir dir;
  const auto file = dir.write("frames.csv", "frame,time_us\n0,0\n");
  EXPECT_EQ(format_error_of([&] { read_frames(file); }),
            file.string() +
                ":1: header 'frame,time_us' (expected frame,t_us, optionally followed by further "
                "columns)");
}

TEST(FormatsFramesFile, RejectsHeaderWithMissingColumn) {
  const ScratchDir dir;
  const auto file = dir.write("frames.csv", "frame\n0\n");
  EXPECT_EQ(format_error_of([&] { read_frames(file); }),
            file.string() +
                ":1: header 'frame' (expected frame,t_us, optionally followed by further columns)");
}

TEST(FormatsFramesFile, RejectsWrongColumnCount) {
  const ScratchDir dir;
  const auto file = dir.write("frames.csv", "frame,t_us\n0,0\n1,16667\n2,33333,7\n");
  EXPECT_EQ(format_error_of([&] { read_frames(file); }),
            file.string() + ":4: 3 fields (expected 2, as in the header)");
}

TEST(FormatsFramesFile, RejectsMissingField) {
  const ScratchDir dir;
  const auto file = dir.write("frames.csv", "frame,t_us\n0\n");
  EXPECT_EQ(format_error_of([&] { read_frames(file); }),
            file.string() + ":2: 1 field (expected 2, as in the header)");
}

TEST(FormatsFramesFile, RejectsNumberWithTrailingGarbage) {
  const ScratchDir dir;
  const auto file = dir.write("frames.csv", "frame,t_us\n0,0\n1,1.5x\n");
  EXPECT_EQ(
      format_error_of([&] { read_frames(file); }),
      file.string() + ":3: t_us '1.5x' is not an integer (expected microseconds as an integer)");
}

TEST(FormatsFramesFile, RejectsNonMonotonicTime) {
  const ScratchDir dir;
  const auto file = dir.write("frames.csv", "frame,t_us\n0,0\n1,2000\n2,1000\n");
  EXPECT_EQ(format_error_of([&] { read_frames(file); }),
            file.string() +
                ":4: t_us 1000 is not after 2000 on line 3 (expected monotonic capture times)");
}

TEST(FormatsFramesFile, RejectsRepeatedTime) {
  const ScratchDir dir;
  const auto file = dir.write("frames.csv", "frame,t_us\n0,0\n1,0\n");
  EXPECT_EQ(
      format_error_of([&] { read_frames(file); }),
      file.string() + ":3: t_us 0 is not after 0 on line 2 (expected monotonic capture times)");
}

TEST(FormatsFramesFile, RejectsFrameGap) {
  const ScratchDir dir;
  const auto file = dir.write("frames.csv", "frame,t_us\n0,0\n2,33333\n");
  EXPECT_EQ(
      format_error_of([&] { read_frames(file); }),
      file.string() +
          ":3: frame 2 is out of sequence (expected 1, frames numbered consecutively from 0)");
}

TEST(FormatsFramesFile, RejectsFramesNotStartingAtZero) {
  const ScratchDir dir;
  const auto file = dir.write("frames.csv", "frame,t_us\n1,0\n");
  EXPECT_EQ(
      format_error_of([&] { read_frames(file); }),
      file.string() +
          ":2: frame 1 is out of sequence (expected 0, frames numbered consecutively from 0)");
}

TEST(FormatsFramesFile, RejectsNegativeTime) {
  const ScratchDir dir;
  const auto file = dir.write("frames.csv", "frame,t_us\n0,-5\n");
  EXPECT_EQ(format_error_of([&] { read_frames(file); }),
            file.string() +
                ":2: t_us -5 is negative (expected microseconds from the start of the recording)");
}

TEST(FormatsFramesFile, RejectsEmptyLineInsideTheTable) {
  const ScratchDir dir;
  const auto file = dir.write("frames.csv", "frame,t_us\n0,0\n\n2,33333\n");
  EXPECT_EQ(format_error_of([&] { read_frames(file); }),
            file.string() + ":3: empty line (expected 2 fields)");
}

}  // namespace
}  // namespace handgrid::formats
