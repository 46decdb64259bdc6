// Minimum-jerk profiles and curved paths.
#include "simulator/motion/minimum_jerk.hpp"

#include <algorithm>

namespace handgrid::sim {

double minimum_jerk(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
}

double minimum_jerk_rate(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return 30.0 * t * t * (1.0 - t) * (1.0 - t);
}

double detour_weight(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  const double u = t * (1.0 - t);
  return 64.0 * u * u * u;
}

cv::Vec3d path_point(const CurvedPath& path, double tau) {
  return path.from_m + (path.to_m - path.from_m) * minimum_jerk(tau) +
         path.detour_m * detour_weight(tau);
}

double path_peak_rate_m(const CurvedPath& path) {
  // The detour's rate 192·u²(1 − 2τ) has no closed-form combination with the straight part's;
  // a fine grid is exact enough for a duration bound.
  constexpr int kSteps = 200;
  double peak = 0.0;
  for (int i = 0; i <= kSteps; ++i) {
    const double t = static_cast<double>(i) / kSteps;
    const double u = t * (1.0 - t);
    const cv::Vec3d rate = (path.to_m - path.from_m) * minimum_jerk_rate(t) +
                           path.detour_m * (192.0 * u * u * (1.0 - 2.0 * t));
    peak = std::max(peak, cv::norm(rate));
  }
  return peak;
}

}  // namespace handgrid::sim
