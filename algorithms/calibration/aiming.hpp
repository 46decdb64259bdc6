// Aiming check after mounting: how much of the volume of interest and of each table zone a
// camera sees, and whether a camera has moved since it was calibrated.
#pragma once

#include "algorithms/geometry/camera_model.hpp"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace handgrid::calibration {

struct WorldBox {
  std::string name;
  cv::Vec3d min_m{};
  cv::Vec3d max_m{};
};

// Share (0..1) of a regular grid of points filling the box (samples_per_axis along each side,
// ends included) that lie in front of the camera and project inside the image, at least
// margin_px from its border.
double visible_share(const CameraCalibration& camera, const cv::Size& image_size,
                     const WorldBox& box, int samples_per_axis = 9, double margin_px = 2.0);

struct BoxVisibility {
  std::string name;
  std::vector<double> share_per_camera;
};

struct AimingLimits {
  double min_volume_share = 0.98;  // the tracker needs every cell in both views
  double min_zone_share = 1.0;
};

struct AimingReport {
  BoxVisibility volume;
  std::vector<BoxVisibility> zones;
  bool good = false;
  std::vector<std::string> reasons;
};

AimingReport check_aiming(const RigCalibration& rig, const WorldBox& volume,
                          const std::vector<WorldBox>& zones, const AimingLimits& limits = {});

struct MovementCheck {
  double rms_px = 0.0;
  double max_px = 0.0;
  bool moved = false;
};

// Features fixed in the world (the board laid back at its calibration place, marks on the desk)
// projected with the stored calibration against where they are seen now. An error over
// max_rms_px means the camera was knocked or the mount sagged.
MovementCheck check_movement(const CameraCalibration& camera,
                             const std::vector<cv::Vec3d>& world_points_m,
                             const std::vector<cv::Point2f>& seen_px, double max_rms_px = 1.5);

}  // namespace handgrid::calibration
