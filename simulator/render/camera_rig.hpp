// Placement of the simulated workbench cameras and the calibration they imply.
#pragma once

#include "algorithms/geometry/camera_model.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace handgrid::sim {

struct CameraPlacement {
  cv::Vec3d position_m;
  cv::Vec3d look_at_m;  // lands on the principal point
  cv::Vec3d up{0.0, 0.0, 1.0};
  double focal_px = 520.0;
  cv::Vec<double, 5> distortion{-0.14, 0.03, 0.0, 0.0, 0.0};  // k1 k2 p1 p2 k3 (OpenCV order)
  cv::Vec2d principal_offset_px{0.0, 0.0};                    // from the image centre
};

// The paper's set-up (Fig. 3): cam0 faces the worker from the far side of the desk, cam1 looks at
// the workspace from the worker's right. Both are axis-aligned, so screen rectangles stay aligned.
CameraPlacement front_camera_placement();
CameraPlacement side_camera_placement();

struct RigOptions {
  int image_width = 640;
  int image_height = 480;
  std::vector<CameraPlacement> cameras{front_camera_placement(), side_camera_placement()};
};

// K from focal length and principal point, D as given, R with rows = camera x (image right),
// y (image down), z (viewing direction) in world coordinates, t = -R * position.
RigCalibration make_rig(const RigOptions& options);

// Other plausible layouts the tracker was not tuned on: index 0 is the default, 1..count-1 change
// heights, angles, focal lengths and distortion. Indices wrap around.
int rig_variant_count();
RigOptions rig_variant(int index);

}  // namespace handgrid::sim
