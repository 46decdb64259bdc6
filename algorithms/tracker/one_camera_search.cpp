// Lattice search of the hand cube on one camera's depth plane.
#include "algorithms/tracker/one_camera_search.hpp"

#include "algorithms/tracker/occupancy_likelihood.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handgrid::tracker {

OneCameraSearch::OneCameraSearch(const RigCalibration& rig, double hand_cube_m, int scale_level,
                                 const OneCameraConfig& config)
    : cameras_(rig.cameras), config_(config) {
  const cv::Size full_size_px(rig.image_width, rig.image_height);
  projections_.reserve(rig.cameras.size());
  for (const CameraCalibration& camera : rig.cameras) {
    projections_.emplace_back(camera, hand_cube_m, full_size_px, scale_level);
  }
  if (config.search_step_m <= 0) throw std::invalid_argument("one camera: search step must be > 0");
  const int half = static_cast<int>(std::lround(config.search_radius_m / config.search_step_m));
  for (int i = -half; i <= half; ++i) {
    for (int j = -half; j <= half; ++j)
      offsets_m_.push_back(config.search_step_m * cv::Vec2d(i, j));
  }
  likelihood_.resize(offsets_m_.size());
}

double OneCameraSearch::depth_sigma_m(double seconds_held) const {
  return std::min(
      config_.max_depth_sigma_m,
      config_.depth_sigma_m + config_.depth_sigma_growth_m_s * std::max(0.0, seconds_held));
}

OneCameraFix OneCameraSearch::search(std::size_t camera, const cv::Vec3d& start_m, double depth_m,
                                     const cv::Mat& mask_integral, float min_likelihood) {
  const CameraCalibration& cam = cameras_.at(camera);
  const cv::Vec3d start_camera = to_camera(cam, start_m);
  if (start_camera[2] <= 0 || depth_m <= 0) return {};
  const cv::Vec3d centre_camera = start_camera * (depth_m / start_camera[2]);
  const auto to_world = [&cam](const cv::Vec3d& p) { return cam.R.t() * (p - cam.t); };

  float best = 0.f;
  for (std::size_t k = 0; k < offsets_m_.size(); ++k) {
    const cv::Vec3d p = centre_camera + cv::Vec3d(offsets_m_[k][0], offsets_m_[k][1], 0);
    const auto r = projections_[camera](to_world(p));
    likelihood_[k] =
        r ? static_cast<float>(skin_pixel_count(mask_integral, *r)) / static_cast<float>(r->area_px)
          : 0.f;
    best = std::max(best, likelihood_[k]);
  }
  OneCameraFix fix;
  fix.likelihood = best;
  if (best <= min_likelihood) return fix;
  cv::Vec2d sum(0, 0);
  double weight = 0;
  for (std::size_t k = 0; k < offsets_m_.size(); ++k) {
    if (likelihood_[k] < config_.plateau_fraction * best) continue;
    sum += static_cast<double>(likelihood_[k]) * offsets_m_[k];
    weight += likelihood_[k];
  }
  const cv::Vec2d offset = sum * (1.0 / weight);
  fix.found = true;
  fix.position_m = to_world(centre_camera + cv::Vec3d(offset[0], offset[1], 0));
  fix.ray_m = cv::normalize(fix.position_m - camera_centre_m(cam));
  return fix;
}

}  // namespace handgrid::tracker
