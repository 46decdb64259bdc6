// Line-aware reading of the CSV files of formats.md: a header, then rows that each know their
// line number, with typed field access whose errors name the file, the line and the column.
#pragma once

#include "algorithms/core/action.hpp"

#include <opencv2/core.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace handgrid::formats {

struct CsvRow {
  int line = 0;
  std::vector<std::string_view> fields;  // views into the owning CsvTable's text
};

class CsvTable {
 public:
  // Reads `file` and checks that its header starts with `columns`. Further header columns are
  // accepted because formats extend with trailing columns; every row must then have as many
  // fields as the header. CRLF line ends, a UTF-8 byte order mark and trailing empty lines are
  // accepted. Fields are not quoted: the formats hold only numbers and action names.
  CsvTable(std::filesystem::path file, std::span<const std::string_view> columns);
  // Rows view the table's own text, so a table stays where it was built.
  CsvTable(const CsvTable&) = delete;
  CsvTable& operator=(const CsvTable&) = delete;

  const std::filesystem::path& file() const { return file_; }
  std::string_view column_name(std::size_t column) const { return header_.at(column); }
  const std::vector<CsvRow>& rows() const { return rows_; }

 private:
  std::filesystem::path file_;
  std::string text_;
  std::vector<std::string_view> header_;
  std::vector<CsvRow> rows_;
};

// Typed access to the fields of one row.
class CsvFields {
 public:
  CsvFields(const CsvTable& table, const CsvRow& row) : table_(table), row_(row) {}

  int line() const { return row_.line; }
  std::string_view name(std::size_t column) const { return table_.column_name(column); }
  bool is_empty(std::size_t column) const { return row_.fields.at(column).empty(); }

  // `expected` completes the message, e.g. "microseconds as an integer".
  std::int64_t integer(std::size_t column, std::string_view expected) const;
  double number(std::size_t column, std::string_view expected) const;
  bool flag(std::size_t column) const;  // "0" or "1"
  Action action(std::size_t column) const;
  // Three number columns from `first_x`, in metres.
  cv::Vec3d position_m(std::size_t first_x) const;
  // As position_m, or nullopt when all three fields are empty; partly empty is an error.
  std::optional<cv::Vec3d> position_or_empty_m(std::size_t first_x) const;

  [[noreturn]] void fail(const std::string& problem) const;

 private:
  // "t_us '1.5x' is not an integer (expected ...)", or "t_us is empty (expected ...)".
  [[noreturn]] void reject(std::size_t column, std::string_view not_what,
                           std::string_view expected) const;

  const CsvTable& table_;
  const CsvRow& row_;
};

// Checks that an integer column increases strictly from row to row and names the earlier row
// when it does not.
class IncreasingColumn {
 public:
  explicit IncreasingColumn(std::string expected) : expected_(std::move(expected)) {}
  void check(const CsvFields& fields, std::size_t column, std::int64_t value);

 private:
  std::string expected_;
  std::optional<std::int64_t> previous_;
  int previous_line_ = 0;
};

}  // namespace handgrid::formats
