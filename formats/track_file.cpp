// track.csv: the position of a lost hand carries no meaning, so it is written as given when finite
// and left empty otherwise, and the reader accepts either.
#include "formats/track_file.hpp"

#include "formats/csv_line.hpp"
#include "formats/csv_table.hpp"
#include "formats/text_file.hpp"

#include <array>
#include <cmath>
#include <string_view>

namespace handgrid::formats {
namespace {

constexpr std::array<std::string_view, 10> kColumns = {
    "frame",  "t_us",        "left_valid", "left_x",  "left_y",
    "left_z", "right_valid", "right_x",    "right_y", "right_z"};

cv::Vec3d read_hand_m(const CsvFields& fields, bool valid, std::size_t first_x) {
  if (valid) return fields.position_m(first_x);
  return fields.position_or_empty_m(first_x).value_or(cv::Vec3d{});
}

bool is_finite(const cv::Vec3d& position_m) {
  return std::isfinite(position_m[0]) && std::isfinite(position_m[1]) &&
         std::isfinite(position_m[2]);
}

void add_hand(CsvLine& line, bool valid, const cv::Vec3d& position_m) {
  line.integer(valid ? 1 : 0);
  if (!valid && !is_finite(position_m)) {
    line.empty_position();
  } else {
    line.position_m(position_m);
  }
}

}  // namespace

std::vector<TrackRow> read_track(const std::filesystem::path& file) {
  const CsvTable table(file, kColumns);
  IncreasingColumn frames("increasing frame indices");
  IncreasingColumn times("monotonic capture times");
  std::vector<TrackRow> rows;
  for (const CsvRow& row : table.rows()) {
    const CsvFields fields(table, row);
    TrackRow track;
    track.frame = fields.integer(0, "a frame index");
    frames.check(fields, 0, track.frame);
    track.t_us = fields.integer(1, "microseconds as an integer");
    times.check(fields, 1, track.t_us);
    track.left_valid = fields.flag(2);
    track.left_m = read_hand_m(fields, track.left_valid, 3);
    track.right_valid = fields.flag(6);
    track.right_m = read_hand_m(fields, track.right_valid, 7);
    rows.push_back(track);
  }
  return rows;
}

void write_track(const std::filesystem::path& file, const std::vector<TrackRow>& rows) {
  std::ofstream out = create_text_file(file);
  out << CsvLine::header(kColumns) << '\n';
  for (const TrackRow& row : rows) {
    CsvLine line;
    line.integer(row.frame).integer(row.t_us);
    add_hand(line, row.left_valid, row.left_m);
    add_hand(line, row.right_valid, row.right_m);
    out << line.str() << '\n';
  }
  finish_text_file(out, file);
}

}  // namespace handgrid::formats
