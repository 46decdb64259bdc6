// A hand's transport from one point to another: how it curves (lift over the desk, sideways bow)
// and how long it takes for this subject.
#pragma once

#include "simulator/motion/motion_context.hpp"
#include "simulator/motion/task_plan.hpp"

#include <opencv2/core.hpp>

namespace handgrid::sim {

enum class Load { empty, carrying };

cv::Vec3d transport_detour_m(const MotionContext& context, Hand hand, const cv::Vec3d& from_m,
                             const cv::Vec3d& to_m, Load load);

// Fitts-like duration for reaching a target of target_width_m, times variation_factor (a
// movement-to-movement factor the caller draws once, so that a duration estimated for scheduling
// equals the one executed).
double transport_duration_s(const MotionContext& context, const cv::Vec3d& from_m,
                            const cv::Vec3d& to_m, const cv::Vec3d& detour_m, double target_width_m,
                            double variation_factor);

}  // namespace handgrid::sim
