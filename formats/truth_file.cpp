// truth.csv: an absent hand is three empty position fields, never a partial position.
#include "formats/truth_file.hpp"

#include "formats/csv_line.hpp"
#include "formats/csv_table.hpp"
#include "formats/text_file.hpp"

#include <array>
#include <string_view>

namespace handgrid::formats {
namespace {

constexpr std::array<std::string_view, 10> kColumns = {
    "frame",   "t_us",    "left_x",  "left_y",      "left_z",
    "right_x", "right_y", "right_z", "left_action", "right_action"};

void add_position(CsvLine& line, const std::optional<cv::Vec3d>& position_m) {
  if (position_m) {
    line.position_m(*position_m);
  } else {
    line.empty_position();
  }
}

}  // namespace

std::vector<TruthRow> read_truth(const std::filesystem::path& file) {
  const CsvTable table(file, kColumns);
  IncreasingColumn frames("increasing frame indices");
  IncreasingColumn times("monotonic capture times");
  std::vector<TruthRow> rows;
  for (const CsvRow& row : table.rows()) {
    const CsvFields fields(table, row);
    TruthRow truth;
    truth.frame = fields.integer(0, "a frame index");
    frames.check(fields, 0, truth.frame);
    truth.t_us = fields.integer(1, "microseconds as an integer");
    times.check(fields, 1, truth.t_us);
    truth.left_m = fields.position_or_empty_m(2);
    truth.right_m = fields.position_or_empty_m(5);
    truth.left_action = fields.action(8);
    truth.right_action = fields.action(9);
    rows.push_back(truth);
  }
  return rows;
}

void write_truth(const std::filesystem::path& file, const std::vector<TruthRow>& rows) {
  std::ofstream out = create_text_file(file);
  out << truth_csv_header() << '\n';
  for (const TruthRow& row : rows) out << truth_csv_line(row) << '\n';
  finish_text_file(out, file);
}

std::string truth_csv_header() { return CsvLine::header(kColumns); }

std::string truth_csv_line(const TruthRow& row) {
  CsvLine line;
  line.integer(row.frame).integer(row.t_us);
  add_position(line, row.left_m);
  add_position(line, row.right_m);
  line.text(action_name(row.left_action)).text(action_name(row.right_action));
  return line.str();
}

}  // namespace handgrid::formats
