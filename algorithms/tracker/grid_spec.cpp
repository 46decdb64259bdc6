// Cell numbering and cell centres of the volume of interest.
#include "algorithms/tracker/grid_spec.hpp"

#include <cmath>

namespace handgrid::tracker {

cv::Vec3i GridSpec::cells_per_axis() const {
  return {static_cast<int>(std::lround(size_m[0] / step_m)),
          static_cast<int>(std::lround(size_m[1] / step_m)),
          static_cast<int>(std::lround(size_m[2] / step_m))};
}

int GridSpec::cell_count() const {
  const cv::Vec3i n = cells_per_axis();
  return n[0] * n[1] * n[2];
}

int GridSpec::cell_index(int ix, int iy, int iz) const {
  const cv::Vec3i n = cells_per_axis();
  return ix + n[0] * (iy + n[1] * iz);
}

cv::Vec3i GridSpec::cell_coordinates(int index) const {
  const cv::Vec3i n = cells_per_axis();
  return {index % n[0], (index / n[0]) % n[1], index / (n[0] * n[1])};
}

cv::Vec3d GridSpec::cell_centre_m(int index) const {
  const cv::Vec3i c = cell_coordinates(index);
  return {origin_m[0] + (c[0] + 0.5) * step_m, origin_m[1] + (c[1] + 0.5) * step_m,
          origin_m[2] + (c[2] + 0.5) * step_m};
}

bool GridSpec::contains(const cv::Vec3d& world_m) const {
  for (int axis = 0; axis < 3; ++axis) {
    const double offset = world_m[axis] - origin_m[axis];
    if (offset < 0.0 || offset > size_m[axis]) return false;
  }
  return true;
}

}  // namespace handgrid::tracker
