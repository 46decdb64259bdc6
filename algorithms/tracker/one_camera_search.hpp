// With one camera left: where on a plane of fixed depth in that camera the hand cube fits the
// camera's skin best. One view fixes the line of sight to a hand, not the distance along it, so
// the distance is given (the hand's last depth seen by two cameras) and only the two image
// directions are searched.
#pragma once

#include "algorithms/geometry/camera_model.hpp"
#include "algorithms/tracker/screen_rectangles.hpp"

#include <opencv2/core.hpp>

#include <cstddef>
#include <vector>

namespace handgrid::tracker {

struct OneCameraConfig {
  double search_radius_m = 0.06;  // half-width of the square lattice on the depth plane
  double search_step_m = 0.01;
  // The fix is the likelihood-weighted mean of the lattice points within this fraction of the
  // best one: the plateau where the cube covers the hand's skin.
  double plateau_fraction = 0.9;
  // How far the held depth may be off: this much at the moment the second camera was lost,
  // growing at the rate a hand moves towards or away from the camera, up to a ceiling. It is
  // the measurement noise along the line of sight and the position uncertainty reported.
  double depth_sigma_m = 0.02;
  double depth_sigma_growth_m_s = 0.1;
  double max_depth_sigma_m = 0.3;
};

struct OneCameraFix {
  bool found = false;
  cv::Vec3d position_m{};
  cv::Vec3d ray_m{0, 0, 1};  // unit line of sight from the camera through position_m (world)
  float likelihood = 0.f;    // skin fraction of the best lattice point
};

class OneCameraSearch {
 public:
  OneCameraSearch(const RigCalibration& rig, double hand_cube_m, int scale_level,
                  const OneCameraConfig& config = {});

  // Searches the plane at `depth_m` (camera z, metres) of `camera` around the point where the
  // line of sight through `start_m` crosses it, in the camera's CV_32S mask integral image at
  // the scale level. Found when the best lattice point's skin fraction exceeds min_likelihood.
  OneCameraFix search(std::size_t camera, const cv::Vec3d& start_m, double depth_m,
                      const cv::Mat& mask_integral, float min_likelihood);

  // The depth uncertainty `seconds_held` after the last depth seen by two cameras.
  double depth_sigma_m(double seconds_held) const;

 private:
  std::vector<CameraCalibration> cameras_;
  std::vector<HandCubeProjection> projections_;  // per camera, as cameras_
  OneCameraConfig config_;
  std::vector<cv::Vec2d> offsets_m_;  // lattice points on the plane, camera x and y
  std::vector<float> likelihood_;     // per lattice point, reused across calls
};

}  // namespace handgrid::tracker
