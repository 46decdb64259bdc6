// frames.csv is the recording's clock, so frame numbering and time order are checked strictly.
#include "formats/frames_file.hpp"

#include "formats/csv_line.hpp"
#include "formats/csv_table.hpp"
#include "formats/text_file.hpp"

#include <array>
#include <string_view>

namespace handgrid::formats {
namespace {

constexpr std::array<std::string_view, 2> kColumns = {"frame", "t_us"};

}  // namespace

std::vector<FrameStamp> read_frames(const std::filesystem::path& file) {
  const CsvTable table(file, kColumns);
  IncreasingColumn times("monotonic capture times");
  std::vector<FrameStamp> frames;
  for (const CsvRow& row : table.rows()) {
    const CsvFields fields(table, row);
    FrameStamp stamp;
    stamp.frame = fields.integer(0, "a frame index");
    const auto expected_frame = static_cast<std::int64_t>(frames.size());
    if (stamp.frame != expected_frame) {
      fields.fail("frame " + std::to_string(stamp.frame) + " is out of sequence (expected " +
                  std::to_string(expected_frame) + ", frames numbered consecutively from 0)");
    }
    stamp.t_us = fields.integer(1, "microseconds as an integer");
    if (stamp.t_us < 0) {
      fields.fail("t_us " + std::to_string(stamp.t_us) +
                  " is negative (expected microseconds from the start of the recording)");
    }
    times.check(fields, 1, stamp.t_us);
    frames.push_back(stamp);
  }
  return frames;
}

void write_frames(const std::filesystem::path& file, const std::vector<FrameStamp>& frames) {
  std::ofstream out = create_text_file(file);
  out << frames_csv_header() << '\n';
  for (const FrameStamp& stamp : frames) out << frames_csv_line(stamp) << '\n';
  finish_text_file(out, file);
}

std::string frames_csv_header() { return CsvLine::header(kColumns); }

std::string frames_csv_line(const FrameStamp& stamp) {
  return CsvLine().integer(stamp.frame).integer(stamp.t_us).str();
}

}  // namespace handgrid::formats
