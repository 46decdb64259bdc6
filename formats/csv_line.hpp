// Builds one CSV line of formats.md, with numbers in a locale-independent form that reads back.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace handgrid::formats {

class CsvLine {
 public:
  // Micrometre resolution, far below any tracker's accuracy, keeps files readable.
  static constexpr int kMetreDecimals = 6;

  static std::string header(std::span<const std::string_view> columns);

  CsvLine& integer(std::int64_t value);
  CsvLine& text(std::string_view value);
  CsvLine& empty();
  // Throws std::invalid_argument for a non-finite coordinate, which no reader would accept.
  CsvLine& position_m(const cv::Vec3d& position_m);
  CsvLine& empty_position();

  // The line without its end.
  const std::string& str() const { return text_; }

 private:
  void separate();

  std::string text_;
  bool first_ = true;
};

}  // namespace handgrid::formats
