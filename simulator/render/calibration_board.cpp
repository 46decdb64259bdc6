// The black squares stand a twentieth of a millimetre proud of the white face: coplanar surfaces
// would tie in the nearest-hit test, and 0.05 mm moves a corner by under 0.03 px at 1 m.
#include "simulator/render/calibration_board.hpp"

#include "algorithms/calibration/charuco_detection.hpp"
#include "simulator/render/material.hpp"
#include "simulator/render/primitives.hpp"

#include <opencv2/aruco.hpp>

#include <cmath>

namespace handgrid::sim {

namespace {

constexpr double kInkHalfThicknessM = 0.000025;

calibration::BoardSpec charuco_spec(const ChessboardTarget& target) {
  calibration::BoardSpec board;
  board.kind = calibration::BoardKind::charuco;
  board.inner_cols = target.inner_cols;
  board.inner_rows = target.inner_rows;
  board.square_m = target.square_m;
  board.marker_m = target.marker_m;
  board.dictionary = target.dictionary;
  return board;
}

// The markers' black cells as one box per run of black cells along a marker row, placed through
// OpenCV's own marker corners so that the print matches what its detector expects.
void add_charuco_print(const ChessboardTarget& target, const BoardPose& pose, int ink,
                       SceneGeometry& scene) {
  const calibration::BoardSpec board = charuco_spec(target);
  const cv::Ptr<cv::aruco::CharucoBoard> cv_board = calibration::opencv_charuco_board(board);
  const cv::Matx33d axes = pose.board_to_world.t();
  const double s = target.square_m;
  std::vector<bool> has_marker(
      static_cast<std::size_t>((target.inner_cols + 1) * (target.inner_rows + 1)), false);
  for (std::size_t m = 0; m < cv_board->ids.size(); ++m) {
    const std::vector<cv::Point3f>& c = cv_board->objPoints[m];
    const cv::Point3d tl = calibration::charuco_point_in_board_frame(board, c[0]);
    const cv::Point3d tr = calibration::charuco_point_in_board_frame(board, c[1]);
    const cv::Point3d bl = calibration::charuco_point_in_board_frame(board, c[3]);
    const cv::Point3d centre = 0.5 * (tr + bl);
    const int i = static_cast<int>(std::floor(centre.x / s)) + 1;
    const int j = static_cast<int>(std::floor(centre.y / s)) + 1;
    has_marker[static_cast<std::size_t>(j * (target.inner_cols + 1) + i)] = true;

    cv::Mat cells;
    const int side = cv_board->dictionary->markerSize + 2;
    cv_board->dictionary->drawMarker(cv_board->ids[m], side, cells, 1);
    const cv::Point3d along_u = (tr - tl) * (1.0 / side), along_v = (bl - tl) * (1.0 / side);
    for (int v = 0; v < side; ++v) {
      for (int u = 0; u < side;) {
        if (cells.at<std::uint8_t>(v, u) != 0) {
          ++u;
          continue;
        }
        int end = u;
        while (end < side && cells.at<std::uint8_t>(v, end) == 0) ++end;
        const cv::Point3d mid = tl + along_u * (0.5 * (u + end)) + along_v * (v + 0.5);
        // Marker edges run along the board axes, so the run's diagonal gives its extents.
        const cv::Point3d diagonal = along_u * (end - u) + along_v;
        const cv::Vec3d half(0.5 * std::abs(diagonal.x), 0.5 * std::abs(diagonal.y),
                             kInkHalfThicknessM);
        scene.primitives.push_back(make_box(
            pose.board_to_world * cv::Vec3d(mid.x, mid.y, kInkHalfThicknessM) + pose.first_corner_m,
            axes, half, ink));
        u = end;
      }
    }
  }
  for (int j = 0; j <= target.inner_rows; ++j) {
    for (int i = 0; i <= target.inner_cols; ++i) {
      if (has_marker[static_cast<std::size_t>(j * (target.inner_cols + 1) + i)]) continue;
      scene.primitives.push_back(make_box(
          pose.board_to_world * cv::Vec3d((i - 0.5) * s, (j - 0.5) * s, kInkHalfThicknessM) +
              pose.first_corner_m,
          axes, {0.5 * s, 0.5 * s, kInkHalfThicknessM}, ink));
    }
  }
}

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
  if (target.marker_m > 0.0) {
    add_charuco_print(target, pose, ink, scene);
    return;
  }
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
