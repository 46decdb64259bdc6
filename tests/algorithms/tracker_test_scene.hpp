// Synthetic cameras and frames for the tracker tests: look-at pinhole cameras around the volume
// and skin-coloured hand cubes drawn where they project.
#pragma once

#include "algorithms/geometry/camera_model.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace handgrid::tracker::test {

// Distortion-free camera at `centre_m` looking at `target_m`, image up towards world +z.
CameraCalibration look_at_camera(const cv::Vec3d& centre_m, const cv::Vec3d& target_m,
                                 double focal_px, cv::Size image_px);

// Camera 0 faces the worker from beyond the desk (looking along -y), camera 1 looks along -x
// from the worker's right: the paper's front and side views of the volume.
RigCalibration front_and_side_rig();

// A frame of `camera` showing grey desk and beige wall, with a filled cube of side `cube_m` of
// skin colour at each of `cubes_m`, nearer cubes drawn over farther ones.
cv::Mat render_cubes(const CameraCalibration& camera, cv::Size image_px,
                     const std::vector<cv::Vec3d>& cubes_m, double cube_m);

// One frame per camera of `rig`, hand cubes of side 0.05 m at `hands_m`.
std::vector<cv::Mat> render_rig_cubes(const RigCalibration& rig,
                                      const std::vector<cv::Vec3d>& hands_m);

// How far ahead of a hand cube's centre the refinement finds the skin's distal edge: a cube
// sliding d past it keeps (0.05 - d) / 0.05 of the side view's rectangle in skin and about 0.95
// of the end-on view's, which is 0.3 of the plateau (SubCellRefinementConfig's
// distal_edge_fraction) at d = 0.034 m. Tests whose truth is the cube's centre use it as the
// edge-to-palm distance, as they set the palm offset to zero.
inline constexpr double kCubeDistalEdge_m = 0.034;

inline const cv::Vec3b kSkinBgr{120, 160, 210};  // RGB (210, 160, 120), a medium skin tone

}  // namespace handgrid::tracker::test
