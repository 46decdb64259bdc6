// Fields are joined with ',' and never quoted: the formats hold only numbers and action names.
#include "formats/csv_line.hpp"

#include "formats/number_text.hpp"

#include <cmath>
#include <stdexcept>

namespace handgrid::formats {

std::string CsvLine::header(std::span<const std::string_view> columns) {
  CsvLine line;
  for (std::string_view column : columns) line.text(column);
  return line.str();
}

void CsvLine::separate() {
  if (!first_) text_ += ',';
  first_ = false;
}

CsvLine& CsvLine::integer(std::int64_t value) {
  separate();
  text_ += std::to_string(value);
  return *this;
}

CsvLine& CsvLine::text(std::string_view value) {
  separate();
  text_ += value;
  return *this;
}

CsvLine& CsvLine::empty() {
  separate();
  return *this;
}

CsvLine& CsvLine::position_m(const cv::Vec3d& position_m) {
  if (!std::isfinite(position_m[0]) || !std::isfinite(position_m[1]) ||
      !std::isfinite(position_m[2])) {
    throw std::invalid_argument(
        "a CSV position must be finite, got (" + format_shortest(position_m[0]) + ", " +
        format_shortest(position_m[1]) + ", " + format_shortest(position_m[2]) + ")");
  }
  for (int axis = 0; axis < 3; ++axis) {
    separate();
    text_ += format_fixed(position_m[axis], kMetreDecimals);
  }
  return *this;
}

CsvLine& CsvLine::empty_position() { return empty().empty().empty(); }

}  // namespace handgrid::formats
