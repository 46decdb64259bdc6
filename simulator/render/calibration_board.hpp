// A printed calibration target as scene primitives: a white board with raised black squares (and,
// on a ChArUco board, ArUco markers in the white squares), posed anywhere in the world, and the
// true world positions of its inner corners.
#pragma once

#include "simulator/render/scene_geometry.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace handgrid::sim {

struct ChessboardTarget {
  int inner_cols = 9;
  int inner_rows = 6;
  double square_m = 0.025;
  double margin_m = 0.025;     // white paper beyond the outer squares
  double thickness_m = 0.003;  // the backing the print is glued to
  // A ChArUco board when marker_m > 0: the markers of cv::aruco dictionary `dictionary` in its
  // white squares, laid out as cv::aruco::CharucoBoard lays them out.
  double marker_m = 0.0;
  int dictionary = 0;
};

// Board frame: origin at the first inner corner (next to the black outer corner square), x along
// a row of inner corners, y down the columns, z out of the printed face.
struct BoardPose {
  cv::Matx33d board_to_world = cv::Matx33d::eye();  // columns: board axes in the world
  cv::Vec3d first_corner_m{};
};

// Square (i, j), i in 0..inner_cols and j in 0..inner_rows, spans board x in [(i-1)s, is] and y
// in [(j-1)s, js]; it is black when i + j is even, so square (0, 0) is the black outer corner.
// A ChArUco board's frame is that of calibration::board_points_m() (origin at the print's bottom
// left inner corner, y up the print); its black squares are those without a marker.
void add_chessboard(const ChessboardTarget& target, const BoardPose& pose, SceneGeometry& scene);

// Inner corners in the world frame, row by row (corner (c, r) at board (c*s, r*s, 0)).
std::vector<cv::Vec3d> chessboard_corners_world_m(const ChessboardTarget& target,
                                                  const BoardPose& pose);

}  // namespace handgrid::sim
