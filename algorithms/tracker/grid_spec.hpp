// The discretised volume of interest: where hands are searched for, one cell per candidate
// location.
#pragma once

#include <opencv2/core.hpp>

namespace handgrid::tracker {

// Defaults are the paper's volume (formats.md world frame) in 5 cm cells: 22 x 10 x 6 = 1320.
// The paper's "1694 locations (22 x 11 x 7)" counts both end points in y and z but not in x;
// cells that tile the stated volume exactly are what the screen rectangles need.
struct GridSpec {
  cv::Vec3d origin_m{0.3, -0.1, 0.0};
  cv::Vec3d size_m{1.1, 0.5, 0.3};
  double step_m = 0.05;
  double hand_cube_m = 0.05;  // side of the cube that stands in for a palm

  // round(size / step) per axis.
  cv::Vec3i cells_per_axis() const;
  int cell_count() const;
  // Cells are numbered with x fastest, then y, then z.
  int cell_index(int ix, int iy, int iz) const;
  cv::Vec3i cell_coordinates(int index) const;
  cv::Vec3d cell_centre_m(int index) const;
  bool contains(const cv::Vec3d& world_m) const;
};

}  // namespace handgrid::tracker
