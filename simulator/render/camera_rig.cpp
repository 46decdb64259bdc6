// Camera placements for the simulated workbench and their conversion to a calibration.
#include "simulator/render/camera_rig.hpp"

#include <stdexcept>

namespace handgrid::sim {

CameraPlacement front_camera_placement() {
  CameraPlacement camera;
  camera.position_m = {0.85, 1.3, 0.8};
  camera.look_at_m = {0.85, 0.13, 0.08};
  camera.focal_px = 520.0;
  camera.distortion = {-0.15, 0.04, 0.0005, -0.0004, 0.0};
  camera.principal_offset_px = {3.5, -2.5};
  return camera;
}

CameraPlacement side_camera_placement() {
  CameraPlacement camera;
  camera.position_m = {2.05, 0.15, 0.78};
  camera.look_at_m = {0.86, 0.15, 0.06};
  camera.focal_px = 500.0;
  camera.distortion = {-0.12, 0.02, -0.0003, 0.0006, 0.0};
  camera.principal_offset_px = {-4.0, 3.0};
  return camera;
}

namespace {

CameraCalibration make_camera(const CameraPlacement& placement, int width, int height) {
  const cv::Vec3d forward = cv::normalize(placement.look_at_m - placement.position_m);
  const cv::Vec3d right_raw = forward.cross(placement.up);
  if (cv::norm(right_raw) < 1e-9) {
    throw std::invalid_argument("camera up vector is parallel to its viewing direction");
  }
  const cv::Vec3d right = cv::normalize(right_raw);
  const cv::Vec3d down = forward.cross(right);

  CameraCalibration camera;
  camera.R = cv::Matx33d(right[0], right[1], right[2], down[0], down[1], down[2], forward[0],
                         forward[1], forward[2]);
  camera.t = -(camera.R * placement.position_m);
  const double cx = 0.5 * (width - 1) + placement.principal_offset_px[0];
  const double cy = 0.5 * (height - 1) + placement.principal_offset_px[1];
  camera.K = cv::Matx33d(placement.focal_px, 0.0, cx, 0.0, placement.focal_px, cy, 0.0, 0.0, 1.0);
  camera.D = placement.distortion;
  return camera;
}

}  // namespace

RigCalibration make_rig(const RigOptions& options) {
  RigCalibration rig;
  rig.image_width = options.image_width;
  rig.image_height = options.image_height;
  for (const CameraPlacement& placement : options.cameras) {
    rig.cameras.push_back(make_camera(placement, options.image_width, options.image_height));
  }
  return rig;
}

namespace {

// Each variant moves both cameras; the comments say what a tracker tuned on the default meets.
RigOptions make_variant(int index) {
  RigOptions options;
  CameraPlacement& front = options.cameras[0];
  CameraPlacement& side = options.cameras[1];
  switch (index) {
    case 1:  // mounted higher and steeper on the scaffold, longer lenses
      front.position_m = {0.85, 1.25, 1.1};
      front.look_at_m = {0.85, 0.12, 0.05};
      front.focal_px = 560.0;
      side.position_m = {2.0, 0.12, 1.1};
      side.look_at_m = {0.85, 0.15, 0.05};
      side.focal_px = 560.0;
      break;
    case 2:  // low and close with wide-angle lenses and stronger barrel distortion
      front.position_m = {0.85, 1.15, 0.55};
      front.look_at_m = {0.85, 0.15, 0.1};
      front.focal_px = 430.0;
      front.distortion = {-0.21, 0.05, 0.0, 0.0, 0.0};
      side.position_m = {1.85, 0.16, 0.55};
      side.look_at_m = {0.85, 0.15, 0.1};
      side.focal_px = 400.0;
      side.distortion = {-0.19, 0.04, 0.0, 0.0, 0.0};
      break;
    case 3:  // not axis-aligned: front camera off to the left, side camera slightly behind
      front.position_m = {0.45, 1.3, 0.85};
      front.look_at_m = {0.85, 0.12, 0.06};
      front.focal_px = 480.0;
      side.position_m = {2.0, -0.25, 0.85};
      side.look_at_m = {0.85, 0.18, 0.06};
      side.focal_px = 480.0;
      break;
    case 4:  // farther away, telephoto, a slight camera roll
      front.position_m = {0.9, 1.6, 0.95};
      front.look_at_m = {0.85, 0.15, 0.08};
      front.up = cv::normalize(cv::Vec3d(0.04, 0.0, 1.0));
      front.focal_px = 640.0;
      side.position_m = {2.35, 0.1, 0.9};
      side.look_at_m = {0.85, 0.15, 0.08};
      side.up = cv::normalize(cv::Vec3d(0.0, -0.05, 1.0));
      side.focal_px = 640.0;
      side.distortion = {-0.08, 0.01, 0.0, 0.0, 0.0};
      break;
    default:
      break;
  }
  return options;
}

}  // namespace

int rig_variant_count() { return 5; }

RigOptions rig_variant(int index) {
  const int count = rig_variant_count();
  return make_variant(((index % count) + count) % count);
}

}  // namespace handgrid::sim
