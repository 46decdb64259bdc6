// The black squares stand a twentieth of a millimetre proud of the white face: coplanar surfaces
// would tie in the nearest-hit test, and 0.05 mm moves a corner by under 0.03 px at 1 m.
#include "simulator/render/calibration_board.hpp"

#include "simulator/render/material.hpp"
#include "simulator/render/primitives.hpp"

namespace handgrid::sim {

namespace {

constexpr double kInkHalfThicknessM = 0.000025;

}  // namespace

void add_chessboard(const ChessboardTarget& target, const BoardPose& pose, SceneGeometry& scene) {
  const int paper = scene.add_material(make_material({232, 232, 226}, SurfaceKind::plain));
  const int ink = scene.add_material(make_material({28, 28, 30}, SurfaceKind::plain));
  const cv::Matx33d axes = pose.board_to_world.t();  // rows: board axes in the world
  const double s = target.square_m;
  auto world = [&](double x, double y, double z) {
    return pose.board_to_world * cv::Vec3d(x, y, z) + pose.first_corner_m;
  };
  const double x0 = -s - target.margin_m, x1 = target.inner_cols * s + target.margin_m;
  const double y0 = -s - target.margin_m, y1 = target.inner_rows * s + target.margin_m;
  scene.primitives.push_back(
      make_box(world(0.5 * (x0 + x1), 0.5 * (y0 + y1), -0.5 * target.thickness_m), axes,
               {0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.5 * target.thickness_m}, paper));
  for (int j = 0; j <= target.inner_rows; ++j) {
    for (int i = 0; i <= target.inner_cols; ++i) {
      if ((i + j) % 2 != 0) continue;
      scene.primitives.push_back(make_box(world((i - 0.5) * s, (j - 0.5) * s, kInkHalfThicknessM),
                                          axes, {0.5 * s, 0.5 * s, kInkHalfThicknessM}, ink));
    }
  }
}

std::vector<cv::Vec3d> chessboard_corners_world_m(const ChessboardTarget& target,
                                                  const BoardPose& pose) {
  std::vector<cv::Vec3d> corners;
  for (int r = 0; r < target.inner_rows; ++r) {
    for (int c = 0; c < target.inner_cols; ++c) {
      corners.push_back(pose.board_to_world *
                            cv::Vec3d(c * target.square_m, r * target.square_m, 0.0) +
                        pose.first_corner_m);
    }
  }
  return corners;
}

}  // namespace handgrid::sim
