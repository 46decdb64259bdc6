// Visibility by sampling: a box seen through a distorting lens has no closed-form outline, and
// 9^3 points cost nothing next to a capture.
#include "algorithms/calibration/aiming.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace handgrid::calibration {

double visible_share(const CameraCalibration& camera, const cv::Size& image_size,
                     const WorldBox& box, int samples_per_axis, double margin_px) {
  if (samples_per_axis < 2) throw std::invalid_argument("visible_share: need two samples per axis");
  int seen = 0, total = 0;
  const double last = samples_per_axis - 1;
  for (int i = 0; i < samples_per_axis; ++i) {
    for (int j = 0; j < samples_per_axis; ++j) {
      for (int k = 0; k < samples_per_axis; ++k) {
        const cv::Vec3d f(i / last, j / last, k / last);
        const cv::Vec3d p = box.min_m + (box.max_m - box.min_m).mul(f);
        ++total;
        // Points far off-axis wrap around under the distortion polynomial; within 60 degrees
        // of the axis a webcam lens's model still holds.
        const cv::Vec3d c = to_camera(camera, p);
        if (c[2] <= 0.0 || std::hypot(c[0], c[1]) > 1.7 * c[2]) continue;
        const cv::Point2d px = project(camera, p);
        if (px.x >= margin_px && px.y >= margin_px && px.x <= image_size.width - 1 - margin_px &&
            px.y <= image_size.height - 1 - margin_px) {
          ++seen;
        }
      }
    }
  }
  return static_cast<double>(seen) / total;
}

AimingReport check_aiming(const RigCalibration& rig, const WorldBox& volume,
                          const std::vector<WorldBox>& zones, const AimingLimits& limits) {
  const cv::Size size(rig.image_width, rig.image_height);
  AimingReport report;
  std::ostringstream text;
  text << std::fixed;
  text.precision(0);
  auto measure = [&](const WorldBox& box, double min_share) {
    BoxVisibility visibility{box.name, {}};
    for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
      const double share = visible_share(rig.cameras[c], size, box);
      visibility.share_per_camera.push_back(share);
      if (share < min_share) {
        text.str("");
        text << "cam" << c << " sees " << share * 100.0 << " % of the " << box.name << " (needs "
             << min_share * 100.0 << " %): turn it toward the volume or widen its view";
        report.reasons.push_back(text.str());
      }
    }
    return visibility;
  };
  report.volume = measure(volume, limits.min_volume_share);
  for (const WorldBox& zone : zones) report.zones.push_back(measure(zone, limits.min_zone_share));
  report.good = report.reasons.empty();
  return report;
}

MovementCheck check_movement(const CameraCalibration& camera,
                             const std::vector<cv::Vec3d>& world_points_m,
                             const std::vector<cv::Point2f>& seen_px, double max_rms_px) {
  if (world_points_m.size() != seen_px.size() || seen_px.empty()) {
    throw std::invalid_argument("check_movement: need one seen pixel per world point");
  }
  MovementCheck check;
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < seen_px.size(); ++i) {
    const cv::Point2d predicted = project(camera, world_points_m[i]);
    const double error = std::hypot(predicted.x - seen_px[i].x, predicted.y - seen_px[i].y);
    sum_sq += error * error;
    check.max_px = std::max(check.max_px, error);
  }
  check.rms_px = std::sqrt(sum_sq / static_cast<double>(seen_px.size()));
  check.moved = check.rms_px > max_rms_px;
  return check;
}

}  // namespace handgrid::calibration
