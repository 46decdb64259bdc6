// Forearm and upper arm from the wrist back to the shoulder, in sleeves or bare.
#pragma once

#include "simulator/render/hand_model.hpp"
#include "simulator/render/render_options.hpp"
#include "simulator/render/scene_geometry.hpp"

#include <opencv2/core.hpp>

namespace handgrid::sim {

struct ArmAppearance {
  int skin_material = 0;    // labelled other_skin
  int sleeve_material = 0;  // labelled clothing
  SleeveLength sleeves = SleeveLength::long_sleeves;
  double sleeve_gap_m = 0.06;
};

// Elbow placed by two-segment reach from the shoulder to the wrist, bending down and outward.
void add_arm(const cv::Vec3d& wrist_m, const cv::Vec3d& shoulder_m, Handedness side,
             const ArmAppearance& appearance, SceneGeometry& scene);

// An arm whose hand is out of the scene hangs by the worker's side under the desk.
cv::Vec3d resting_wrist_m(const cv::Vec3d& shoulder_m);

}  // namespace handgrid::sim
