// actions.csv: one row per decoded input row; confidences that may follow are ignored.
#include "formats/actions_file.hpp"

#include "formats/csv_line.hpp"
#include "formats/csv_table.hpp"
#include "formats/text_file.hpp"

#include <array>
#include <string_view>

namespace handgrid::formats {
namespace {

constexpr std::array<std::string_view, 4> kColumns = {"frame", "t_us", "left_action",
                                                      "right_action"};

}  // namespace

std::vector<ActionRow> read_actions(const std::filesystem::path& file) {
  const CsvTable table(file, kColumns);
  IncreasingColumn frames("increasing frame indices");
  IncreasingColumn times("monotonic capture times");
  std::vector<ActionRow> rows;
  for (const CsvRow& row : table.rows()) {
    const CsvFields fields(table, row);
    ActionRow action;
    action.frame = fields.integer(0, "a frame index");
    frames.check(fields, 0, action.frame);
    action.t_us = fields.integer(1, "microseconds as an integer");
    times.check(fields, 1, action.t_us);
    action.left_action = fields.action(2);
    action.right_action = fields.action(3);
    rows.push_back(action);
  }
  return rows;
}

void write_actions(const std::filesystem::path& file, const std::vector<ActionRow>& rows) {
  std::ofstream out = create_text_file(file);
  out << CsvLine::header(kColumns) << '\n';
  for (const ActionRow& row : rows) {
    out << CsvLine()
               .integer(row.frame)
               .integer(row.t_us)
               .text(action_name(row.left_action))
               .text(action_name(row.right_action))
               .str()
        << '\n';
  }
  finish_text_file(out, file);
}

}  // namespace handgrid::formats
