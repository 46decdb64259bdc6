// Two-segment inverse kinematics shared by the fingers, the thumb and the arms.
#pragma once

#include <opencv2/core.hpp>

namespace handgrid::sim {

struct LimbJoints {
  cv::Vec3d middle_m;  // elbow, or the thumb's middle joint
  cv::Vec3d end_m;     // the target, or as close to it as the segments reach
};

// Segments of length a then b from start toward target; the middle joint bends toward bend_hint.
LimbJoints solve_two_segments(const cv::Vec3d& start_m, const cv::Vec3d& target_m, double a_m,
                              double b_m, const cv::Vec3d& bend_hint);

}  // namespace handgrid::sim
