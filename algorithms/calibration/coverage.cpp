// Coverage counted per view rather than per corner, so one board filling a region once does not
// look like many views of it.
#include "algorithms/calibration/coverage.hpp"

#include <algorithm>
#include <stdexcept>

namespace handgrid::calibration {

CoverageMap::CoverageMap(const cv::Size& image_size, int cols, int rows)
    : image_size_(image_size),
      cols_(cols),
      rows_(rows),
      cell_views_(static_cast<std::size_t>(cols) * rows, 0) {
  if (cols < 1 || rows < 1 || image_size.width < 1 || image_size.height < 1) {
    throw std::invalid_argument("CoverageMap: empty image or grid");
  }
}

void CoverageMap::add_view(const std::vector<cv::Point2f>& corners) {
  std::vector<std::uint8_t> cell_hit(cell_views_.size(), 0);
  std::array<std::uint8_t, 9> region_hit{};
  for (const cv::Point2f& p : corners) {
    if (p.x < 0.0f || p.y < 0.0f || p.x >= image_size_.width || p.y >= image_size_.height) {
      continue;
    }
    const double u = p.x / image_size_.width, v = p.y / image_size_.height;
    const int col = std::min(cols_ - 1, static_cast<int>(u * cols_));
    const int row = std::min(rows_ - 1, static_cast<int>(v * rows_));
    cell_hit[static_cast<std::size_t>(row * cols_ + col)] = 1;
    const int region_col = std::min(2, static_cast<int>(u * 3.0));
    const int region_row = std::min(2, static_cast<int>(v * 3.0));
    region_hit[static_cast<std::size_t>(region_row * 3 + region_col)] = 1;
  }
  for (std::size_t i = 0; i < cell_hit.size(); ++i) cell_views_[i] += cell_hit[i];
  for (std::size_t i = 0; i < region_hit.size(); ++i) region_views_[i] += region_hit[i];
}

int CoverageMap::views_in_cell(int col, int row) const {
  return cell_views_[static_cast<std::size_t>(row * cols_ + col)];
}

double CoverageMap::covered_cell_share() const {
  const auto covered =
      std::count_if(cell_views_.begin(), cell_views_.end(), [](int views) { return views > 0; });
  return static_cast<double>(covered) / static_cast<double>(cell_views_.size());
}

const std::array<std::string, 9>& CoverageMap::region_names() {
  static const std::array<std::string, 9> kNames = {"top left",    "top",    "top right",
                                                    "left",        "centre", "right",
                                                    "bottom left", "bottom", "bottom right"};
  return kNames;
}

std::vector<std::string> CoverageMap::text_rows() const {
  std::vector<std::string> text;
  for (int row = 0; row < rows_; ++row) {
    std::string line;
    for (int col = 0; col < cols_; ++col) {
      const int views = views_in_cell(col, row);
      line += views == 0 ? '.' : views > 9 ? '+' : static_cast<char>('0' + views);
    }
    text.push_back(line);
  }
  return text;
}

}  // namespace handgrid::calibration
