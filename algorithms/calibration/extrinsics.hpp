// Each camera's pose in the desk frame (formats.md) from one view of the board laid flat on the
// desk at a known place, and how well the two cameras then agree on the board's corners.
#pragma once

#include "algorithms/calibration/board.hpp"
#include "algorithms/geometry/camera_model.hpp"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace handgrid::calibration {

// The board lies printed face up on the desk. Its first corner (the canonical order's corner 0,
// next to a black corner square) sits at first_corner_m; its x axis (along a row of corners)
// points along the world x axis turned by yaw_rad about +z.
struct DeskBoardPlacement {
  cv::Vec3d first_corner_m{0.0, 0.0, 0.0};
  double yaw_rad = 0.0;
};

// Inner corners in the world frame, metres, in canonical order.
std::vector<cv::Vec3d> board_corners_world_m(const BoardSpec& board,
                                             const DeskBoardPlacement& placement);

struct CameraPose {
  cv::Matx33d R = cv::Matx33d::eye();  // world -> camera
  cv::Vec3d t{};                       // world -> camera, metres
  double rms_px = 0.0;                 // board corners reprojected with this pose
  cv::Vec3d centre_m{};                // camera position in the world
};

// intrinsics: K and D of the camera (R, t ignored). view canonical (canonical_view()), at least
// four corners. Planar IPPE followed by Levenberg-Marquardt refinement.
CameraPose solve_camera_pose(const CameraCalibration& intrinsics, const BoardView& view,
                             const BoardSpec& board, const DeskBoardPlacement& placement);

struct BoardAgreement {
  double mean_error_m = 0.0;  // triangulated corner to its known world position
  double max_error_m = 0.0;
  int corners = 0;
};

// Triangulates every corner all cameras see from their pixels and compares with the known
// positions (indexed by corner id). view_per_camera[i] belongs to cameras[i]; all canonical.
BoardAgreement board_agreement(const std::vector<CameraCalibration>& cameras,
                               const std::vector<BoardView>& view_per_camera,
                               const std::vector<cv::Vec3d>& world_corners_m);

struct ExtrinsicLimits {
  double max_rms_px = 1.0;
  double max_mean_agreement_m = 0.005;
};

struct ExtrinsicVerdict {
  bool good = false;
  std::vector<std::string> reasons;
};

ExtrinsicVerdict judge_extrinsics(const std::vector<CameraPose>& poses,
                                  const BoardAgreement& agreement,
                                  const ExtrinsicLimits& limits = {});

}  // namespace handgrid::calibration
