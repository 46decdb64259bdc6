// Where the hands go on the desk: rest poses, grasp points at the slide and in the bolt box, and
// the working points at the tower, all as palm positions (the palm sits above the fingertips).
#pragma once

#include "simulator/motion/hand_timeline.hpp"
#include "simulator/motion/motion_context.hpp"
#include "simulator/motion/task_plan.hpp"

#include <opencv2/core.hpp>

namespace handgrid::sim {

HandPose rest_pose(const MotionContext& context, Hand hand);

// Highest palm height the planner aims for: a little under the volume's top, leaving room for
// tremor.
double palm_ceiling_z(const WorkbenchLayout& layout);
double tower_top_z(const WorkbenchLayout& layout, int cubes_on_tower);

cv::Vec3d cube_grasp_point(const MotionContext& context);
cv::Vec3d bolt_grasp_point(const MotionContext& context);
// Palm over the tower while the next cube goes down onto it.
cv::Vec3d cube_place_point(const MotionContext& context, int cubes_on_tower);
// Palm beside a hole in the tower's top face, on the side the hand comes from.
cv::Vec3d bolt_insert_point(const MotionContext& context, int cubes_on_tower, Hand hand);
// Palm against the tower's side (or the board), holding it still for the other hand.
cv::Vec3d steady_point(const MotionContext& context, int cubes_on_tower, Hand hand);

// Heading of a hand moving from → to, mixed with its habitual yaw (yaw 0 = fingers along +y).
double heading_yaw_rad(const MotionContext& context, Hand hand, const cv::Vec3d& from,
                       const cv::Vec3d& to);

}  // namespace handgrid::sim
