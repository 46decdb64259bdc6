// Closed-form two-segment reach: law of cosines in the plane of start, target and bend hint.
#include "simulator/render/limb_ik.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::sim {

LimbJoints solve_two_segments(const cv::Vec3d& start_m, const cv::Vec3d& target_m, double a_m,
                              double b_m, const cv::Vec3d& bend_hint) {
  cv::Vec3d to_target = target_m - start_m;
  double distance = cv::norm(to_target);
  const cv::Vec3d axis = distance > 1e-9 ? to_target / distance : cv::normalize(bend_hint);
  // Never fully straight nor folded onto itself: keeps the bend direction defined.
  distance = std::clamp(distance, std::abs(a_m - b_m) + 1e-4, (a_m + b_m) * 0.999);
  const double along = (a_m * a_m + distance * distance - b_m * b_m) / (2.0 * distance);
  const double across = std::sqrt(std::max(a_m * a_m - along * along, 0.0));
  cv::Vec3d perpendicular = bend_hint - axis * bend_hint.dot(axis);
  if (cv::norm(perpendicular) < 1e-9) {
    perpendicular = axis.cross(cv::Vec3d(0.0, 0.0, 1.0));
    if (cv::norm(perpendicular) < 1e-9) perpendicular = cv::Vec3d(1.0, 0.0, 0.0);
  }
  perpendicular = cv::normalize(perpendicular);
  LimbJoints joints;
  joints.middle_m = start_m + axis * along + perpendicular * across;
  joints.end_m = start_m + axis * distance;
  return joints;
}

}  // namespace handgrid::sim
