// Desk geometry turned into palm targets, with the subject's scatter.
#include "simulator/motion/hand_targets.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::sim {
namespace {

// The palm centre sits this far above what the fingers hold.
constexpr double kPalmAboveGrip_m = 0.02;
// Targets keep this distance from their zone's walls so that scatter and tremor stay inside.
constexpr double kZoneMargin_m = 0.02;

cv::Vec3d clamp_into(const Box& box, const cv::Vec3d& p, double margin_m) {
  return {std::clamp(p[0], box.min_m[0] + margin_m, box.max_m[0] - margin_m),
          std::clamp(p[1], box.min_m[1] + margin_m, box.max_m[1] - margin_m), p[2]};
}

}  // namespace

HandPose rest_pose(const MotionContext& context, Hand hand) {
  const bool left = hand == Hand::left;
  HandPose pose;
  pose.palm_m = left ? context.layout.left_rest_m + context.style.left_rest_offset_m
                     : context.layout.right_rest_m + context.style.right_rest_offset_m;
  pose.grasp = 0.35;  // relaxed, fingers half curled
  pose.pinch = 0.0;
  pose.yaw_rad = left ? context.style.left_yaw_habit_rad : context.style.right_yaw_habit_rad;
  pose.pitch_rad = -0.15;
  return pose;
}

double palm_ceiling_z(const WorkbenchLayout& layout) { return layout.volume.max_m[2] - 0.015; }

double tower_top_z(const WorkbenchLayout& layout, int cubes_on_tower) {
  return layout.tower_base_m[2] + cubes_on_tower * layout.cube_side_m;
}

cv::Vec3d cube_grasp_point(const MotionContext& context) {
  const WorkbenchLayout& layout = context.layout;
  const double scatter = context.style.endpoint_scatter_m;
  cv::Vec3d p = layout.slide_front_cube_m;
  p[0] += context.random.bounded_normal(0.0, scatter, 2.0);
  p[1] += context.random.bounded_normal(0.0, scatter, 2.0);
  p[2] += layout.cube_side_m * 0.5 + kPalmAboveGrip_m;
  return clamp_into(layout.cube_vendor_zone, p, kZoneMargin_m);
}

cv::Vec3d bolt_grasp_point(const MotionContext& context) {
  const Box& box = context.layout.bolt_box;
  const double scatter = context.style.endpoint_scatter_m;
  // Bolts lie anywhere in the box; the subject's scatter adds to where the hand dips in.
  cv::Vec3d p(context.random.uniform(box.min_m[0] + 0.02, box.max_m[0] - 0.02),
              context.random.uniform(box.min_m[1] + 0.02, box.max_m[1] - 0.02),
              box.max_m[2] + kPalmAboveGrip_m * 0.5 + context.random.uniform(-0.005, 0.01));
  p[0] += context.random.bounded_normal(0.0, scatter, 2.0);
  p[1] += context.random.bounded_normal(0.0, scatter, 2.0);
  return clamp_into(context.layout.bolt_box_zone, p, kZoneMargin_m);
}

cv::Vec3d cube_place_point(const MotionContext& context, int cubes_on_tower) {
  const WorkbenchLayout& layout = context.layout;
  cv::Vec3d p = layout.tower_base_m;
  p[0] += context.random.bounded_normal(0.0, 0.004, 2.0);
  p[1] += context.random.bounded_normal(0.0, 0.004, 2.0);
  p[2] = tower_top_z(layout, cubes_on_tower) + layout.cube_side_m + kPalmAboveGrip_m * 0.75;
  return p;
}

cv::Vec3d bolt_insert_point(const MotionContext& context, int cubes_on_tower, Hand hand) {
  const WorkbenchLayout& layout = context.layout;
  const double half = layout.cube_side_m * 0.3;  // holes spread over the top face
  const double side = hand == Hand::left ? -1.0 : 1.0;
  cv::Vec3d p = layout.tower_base_m;
  p[0] += context.random.uniform(-half, half) + side * 0.025;
  p[1] += context.random.uniform(-half, half) - 0.01;
  p[2] = tower_top_z(layout, cubes_on_tower) + 0.025;
  return p;
}

cv::Vec3d steady_point(const MotionContext& context, int cubes_on_tower, Hand hand) {
  const WorkbenchLayout& layout = context.layout;
  const double side = hand == Hand::left ? -1.0 : 1.0;
  cv::Vec3d p = layout.tower_base_m;
  p[0] += side * (layout.cube_side_m * 0.5 + 0.03);
  p[1] += context.random.uniform(-0.02, 0.0);
  p[2] = std::max(0.04, tower_top_z(layout, cubes_on_tower) - 0.015);
  return p;
}

double heading_yaw_rad(const MotionContext& context, Hand hand, const cv::Vec3d& from,
                       const cv::Vec3d& to) {
  const double habit =
      hand == Hand::left ? context.style.left_yaw_habit_rad : context.style.right_yaw_habit_rad;
  const cv::Vec3d d = to - from;
  if (std::hypot(d[0], d[1]) < 0.02) return habit;
  // Fingers along (−sin yaw, cos yaw): yaw = atan2(−dx, dy).
  const double heading = std::atan2(-d[0], std::max(d[1], 0.05));
  return std::clamp(habit + context.style.yaw_follow * (heading - habit), -1.3, 1.3);
}

}  // namespace handgrid::sim
