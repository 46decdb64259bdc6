// The CSV reader keeps the whole (small) file text and splits it once, so that rows carry their
// line numbers into every later error.
#include "formats/csv_table.hpp"

#include "formats/format_error.hpp"
#include "formats/number_text.hpp"
#include "formats/text_file.hpp"

#include <algorithm>

namespace handgrid::formats {
namespace {

std::string joined(std::span<const std::string_view> parts, std::string_view separator) {
  std::string text;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) text += separator;
    text += parts[i];
  }
  return text;
}

std::vector<std::string_view> split_lines(std::string_view text) {
  constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
  if (text.starts_with(kByteOrderMark)) text.remove_prefix(kByteOrderMark.size());
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (line.ends_with('\r')) line.remove_suffix(1);
    lines.push_back(line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}

std::string_view trimmed(std::string_view field) {
  while (!field.empty() && (field.front() == ' ' || field.front() == '\t')) field.remove_prefix(1);
  while (!field.empty() && (field.back() == ' ' || field.back() == '\t')) field.remove_suffix(1);
  return field;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  while (true) {
    const std::size_t comma = line.find(',');
    fields.push_back(trimmed(line.substr(0, comma)));
    if (comma == std::string_view::npos) return fields;
    line.remove_prefix(comma + 1);
  }
}

std::string action_vocabulary() {
  std::vector<std::string_view> names;
  for (Action action : kAllActions) names.push_back(action_name(action));
  return joined(names, ", ");
}

}  // namespace

CsvTable::CsvTable(std::filesystem::path file, std::span<const std::string_view> columns)
    : file_(std::move(file)) {
  const std::string header_text = joined(columns, ",");
  text_ = read_text_file(file_, "a CSV file with header " + header_text);
  const std::vector<std::string_view> lines = split_lines(text_);
  if (lines.empty()) throw FormatError(file_, 0, "is empty (expected header " + header_text + ")");

  header_ = split_fields(lines.front());
  const bool header_matches = header_.size() >= columns.size() &&
                              std::equal(columns.begin(), columns.end(), header_.begin());
  if (!header_matches) {
    throw FormatError(file_, 1,
                      "header '" + std::string(lines.front()) + "' (expected " + header_text +
                          ", optionally followed by further columns)");
  }

  for (std::size_t i = 1; i < lines.size(); ++i) {
    const int line = static_cast<int>(i) + 1;
    if (lines[i].empty()) {
      throw FormatError(file_, line,
                        "empty line (expected " + std::to_string(header_.size()) + " fields)");
    }
    std::vector<std::string_view> fields = split_fields(lines[i]);
    if (fields.size() != header_.size()) {
      throw FormatError(file_, line,
                        std::to_string(fields.size()) +
                            (fields.size() == 1 ? " field" : " fields") + " (expected " +
                            std::to_string(header_.size()) + ", as in the header)");
    }
    rows_.push_back(CsvRow{line, std::move(fields)});
  }
}

std::int64_t CsvFields::integer(std::size_t column, std::string_view expected) const {
  const std::optional<std::int64_t> value = parse_integer(row_.fields.at(column));
  if (!value) reject(column, "an integer", expected);
  return *value;
}

double CsvFields::number(std::size_t column, std::string_view expected) const {
  const std::optional<double> value = parse_finite_number(row_.fields.at(column));
  if (!value) reject(column, "a finite number", expected);
  return *value;
}

bool CsvFields::flag(std::size_t column) const {
  const std::string_view text = row_.fields.at(column);
  if (text == "0") return false;
  if (text == "1") return true;
  reject(column, "a flag", "0 or 1");
}

Action CsvFields::action(std::size_t column) const {
  const std::optional<Action> action = parse_action(row_.fields.at(column));
  if (!action) reject(column, "an action", "one of " + action_vocabulary());
  return *action;
}

cv::Vec3d CsvFields::position_m(std::size_t first_x) const {
  cv::Vec3d position_m;
  for (int axis = 0; axis < 3; ++axis) {
    position_m[axis] = number(first_x + static_cast<std::size_t>(axis), "metres");
  }
  return position_m;
}

std::optional<cv::Vec3d> CsvFields::position_or_empty_m(std::size_t first_x) const {
  int empty_count = 0;
  std::size_t empty_column = first_x;
  std::size_t filled_column = first_x;
  for (std::size_t column = first_x; column < first_x + 3; ++column) {
    if (is_empty(column)) {
      ++empty_count;
      empty_column = column;
    } else {
      filled_column = column;
    }
  }
  if (empty_count == 3) return std::nullopt;
  if (empty_count > 0) {
    fail(std::string(name(empty_column)) + " is empty but " + std::string(name(filled_column)) +
         " is not (expected " + std::string(name(first_x)) + ", " + std::string(name(first_x + 1)) +
         ", " + std::string(name(first_x + 2)) + " all given, or all empty for an absent hand)");
  }
  return position_m(first_x);
}

void CsvFields::reject(std::size_t column, std::string_view not_what,
                       std::string_view expected) const {
  const std::string_view text = row_.fields.at(column);
  const std::string problem = text.empty() ? std::string(name(column)) + " is empty"
                                           : std::string(name(column)) + " '" + std::string(text) +
                                                 "' is not " + std::string(not_what);
  fail(problem + " (expected " + std::string(expected) + ")");
}

void CsvFields::fail(const std::string& problem) const {
  throw FormatError(table_.file(), row_.line, problem);
}

void IncreasingColumn::check(const CsvFields& fields, std::size_t column, std::int64_t value) {
  if (previous_ && value <= *previous_) {
    fields.fail(std::string(fields.name(column)) + " " + std::to_string(value) + " is not after " +
                std::to_string(*previous_) + " on line " + std::to_string(previous_line_) +
                " (expected " + expected_ + ")");
  }
  previous_ = value;
  previous_line_ = fields.line();
}

}  // namespace handgrid::formats
