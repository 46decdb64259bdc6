// Rendered calibration images with known truth: the chessboard in the simulated workbench, held
// in the air at varied poses in front of one camera or laid on the desk for both.
#pragma once

#include "algorithms/geometry/camera_model.hpp"
#include "simulator/render/calibration_board.hpp"
#include "simulator/render/camera_rays.hpp"
#include "simulator/render/render_options.hpp"
#include "simulator/render/scene.hpp"
#include "simulator/workbench_layout.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace handgrid::sim {

class CalibrationViewRenderer {
 public:
  // supersample: rays per pixel along each axis, averaged in linear light; the renderer casts one
  // ray per pixel, and 2x2 keeps the board's edges from stair-stepping the corner positions.
  // Each camera's pixel rays are traced once here (the costly undistortion of every pixel).
  CalibrationViewRenderer(const RigCalibration& rig, const WorkbenchLayout& layout,
                          const RenderOptions& options, int supersample = 2);

  // BGR image of the rig's camera through the sensor model; the worker is away (hands absent,
  // torso kept).
  cv::Mat render(int camera_index, const ChessboardTarget& target, const BoardPose& pose,
                 std::int64_t frame_index) const;

  const RigCalibration& rig() const { return rig_; }

 private:
  RigCalibration rig_;
  RenderOptions options_;
  WorkbenchScene scene_;
  int supersample_;
  std::vector<CameraRays> rays_;
};

// `count` board poses in front of the camera, between near_m and far_m from it, whose corners
// all land inside the image at least margin_px from its border: centres spread over the image
// in turn, tilted up to max_tilt_rad toward varied sides. Deterministic for a seed.
struct AirPoseOptions {
  int count = 16;
  double near_m = 0.45;
  double far_m = 0.95;
  double max_tilt_rad = 0.75;
  double margin_px = 12.0;
  std::uint64_t seed = 1;
};

std::vector<BoardPose> air_board_poses(const CameraCalibration& camera, const cv::Size& image_size,
                                       const ChessboardTarget& target,
                                       const AirPoseOptions& options);

// The board printed face up on the simulated desk's tower board, first corner toward the
// worker's left front (the documented extrinsic set-up), seen by both default cameras.
BoardPose desk_board_pose(const WorkbenchLayout& layout, const ChessboardTarget& target);

}  // namespace handgrid::sim
