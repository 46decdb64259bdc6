// A hand built from HandState: palm, jointed fingers and thumb whose flexion follows grasp/pinch.
#pragma once

#include "simulator/render/scene_geometry.hpp"
#include "simulator/worker_frame.hpp"

#include <opencv2/core.hpp>

#include <array>

namespace handgrid::sim {

enum class Handedness { left, right };

struct HandAxes {
  cv::Vec3d forward;  // along the straight fingers
  cv::Vec3d lateral;  // +x at zero yaw: the right hand's little-finger side
  cv::Vec3d back;     // out of the back of the hand; the palm faces -back
};

HandAxes hand_axes(const HandState& hand);

struct HandPose {
  HandAxes axes;
  cv::Vec3d palm_m;
  cv::Vec3d wrist_m;
  // Index, middle, ring, little: knuckle, two middle joints, tip.
  std::array<std::array<cv::Vec3d, 4>, 4> fingers_m;
  std::array<cv::Vec3d, 4> thumb_m;  // base in the palm, two joints, tip
  cv::Vec3d held_cube_centre_m;      // where a carried cube sits between palm and fingers
};

// The left hand is the mirror image of the right about the hand's forward/back plane.
HandPose hand_pose(const HandState& hand, Handedness side);

// Palm, phalanges, thumb and wrist, all labelled as this hand's skin, plus shadow casters.
void add_hand(const HandPose& pose, Handedness side, const cv::Vec3d& skin_srgb,
              SceneGeometry& scene);

}  // namespace handgrid::sim
