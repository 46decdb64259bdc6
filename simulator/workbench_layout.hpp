// Geometry of the simulated JAHIR workbench in the world frame of formats.md (metres; origin at the
// desk's left front corner, x to the worker's right, y away from the worker, z up). Shared by the
// motion model (where the hands go) and the renderer (where the objects are drawn).
#pragma once

#include <opencv2/core.hpp>

namespace handgrid::sim {

struct Box {
  cv::Vec3d min_m;
  cv::Vec3d max_m;
  cv::Vec3d centre_m() const { return (min_m + max_m) * 0.5; }
};

struct WorkbenchLayout {
  // Desk top, z = 0. The worker sits at y < 0, centred on worker_x_m.
  double desk_width_m = 1.8;
  double desk_depth_m = 0.9;
  double worker_x_m = 0.85;
  double worker_shoulder_y_m = -0.25;  // shoulders, behind the desk edge
  double worker_shoulder_z_m = 0.35;
  double shoulder_half_width_m = 0.19;

  // Tower base board near the centre; cubes are stacked on it.
  cv::Vec3d tower_base_m{0.85, 0.18, 0.0};
  double cube_side_m = 0.04;
  int cubes_per_tower = 6;

  // Cube slide on the worker's right; the foremost cube sits at the handover position.
  cv::Vec3d slide_front_cube_m{1.22, 0.24, 0.03};
  cv::Vec3d slide_direction{0.35, 0.94, 0.0};  // up-slide, away from the worker

  // Bolt box on the worker's left.
  Box bolt_box{{0.36, 0.02, 0.0}, {0.52, 0.14, 0.05}};

  // Where the hands rest when idle.
  cv::Vec3d left_rest_m{0.62, -0.02, 0.03};
  cv::Vec3d right_rest_m{1.06, -0.02, 0.03};

  // The paper's volume of interest.
  Box volume{{0.3, -0.1, 0.0}, {1.4, 0.4, 0.3}};

  // Table zones as the recogniser uses them (formats.md: cube_vendor, bolt_box, tower).
  Box cube_vendor_zone{{1.08, 0.12, 0.0}, {1.38, 0.40, 0.20}};
  Box bolt_box_zone{{0.30, -0.04, 0.0}, {0.58, 0.20, 0.20}};
  Box tower_zone{{0.72, 0.06, 0.0}, {0.98, 0.32, 0.35}};
};

}  // namespace handgrid::sim
