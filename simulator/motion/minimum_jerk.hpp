// Minimum-jerk point-to-point movement (Flash & Hogan) and the smooth detour that curves it.
#pragma once

#include <opencv2/core.hpp>

namespace handgrid::sim {

// Normalised position s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ for τ in [0, 1] (clamped outside): rest to rest
// with zero velocity and acceleration at both ends.
double minimum_jerk(double tau);
// ds/dτ; peaks at 1.875 for τ = 0.5.
double minimum_jerk_rate(double tau);

// 64·τ³(1 − τ)³: 0 at both ends with zero first and second derivatives, 1 at τ = 0.5. Adding it
// times an offset to a minimum-jerk path bends the path through a via point mid-way (the hand
// lifts over the desk, bows sideways) without breaking continuity at the segment ends.
double detour_weight(double tau);

struct CurvedPath {
  cv::Vec3d from_m;
  cv::Vec3d to_m;
  cv::Vec3d detour_m;  // displacement from the straight line at mid-course
};

cv::Vec3d path_point(const CurvedPath& path, double tau);

// max over τ of |d path_point / dτ| in metres: the path's peak speed times its duration.
double path_peak_rate_m(const CurvedPath& path);

}  // namespace handgrid::sim
