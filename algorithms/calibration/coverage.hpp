// Where in the image the board's corners have been seen: a grid of cells, and the nine named
// regions (top left ... bottom right) a verdict can point the integrator to.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace handgrid::calibration {

class CoverageMap {
 public:
  CoverageMap(const cv::Size& image_size, int cols = 8, int rows = 6);

  // Adds one view's corners; each cell and region counts the view once however many corners of
  // it fall there.
  void add_view(const std::vector<cv::Point2f>& corners);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  int views_in_cell(int col, int row) const;
  double covered_cell_share() const;  // cells with at least one view, of all cells

  // Regions in reading order: top left, top, top right, left, centre, right, bottom left, bottom,
  // bottom right.
  static const std::array<std::string, 9>& region_names();
  int views_in_region(int region) const { return region_views_[static_cast<std::size_t>(region)]; }

  // One text row per grid row: '.' for an empty cell, '1'..'9' views, '+' for more.
  std::vector<std::string> text_rows() const;

 private:
  cv::Size image_size_;
  int cols_;
  int rows_;
  std::vector<int> cell_views_;
  std::array<int, 9> region_views_{};
};

}  // namespace handgrid::calibration
