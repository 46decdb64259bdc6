// Arm segments with adult proportions; the sleeve is wider than the arm, so it hides the skin
// capsule it overlaps and only the bare part below the cuff shows.
#include "simulator/render/arm_model.hpp"

#include "simulator/render/limb_ik.hpp"

namespace handgrid::sim {

namespace {

constexpr double kUpperArmM = 0.29;
constexpr double kForearmM = 0.26;

}  // namespace

cv::Vec3d resting_wrist_m(const cv::Vec3d& shoulder_m) {
  return shoulder_m + cv::Vec3d(0.0, 0.2, -0.5);
}

void add_arm(const cv::Vec3d& wrist_m, const cv::Vec3d& shoulder_m, Handedness side,
             const ArmAppearance& appearance, SceneGeometry& scene) {
  const double outward = side == Handedness::right ? 1.0 : -1.0;
  const cv::Vec3d bend_hint(0.7 * outward, -0.3, -0.7);
  const cv::Vec3d elbow =
      solve_two_segments(shoulder_m, wrist_m, kUpperArmM, kForearmM, bend_hint).middle_m;
  const cv::Vec3d up_forearm = cv::normalize(elbow - wrist_m);
  const cv::Vec3d up_arm = shoulder_m - elbow;
  const int skin = appearance.skin_material;
  const int sleeve = appearance.sleeve_material;

  const std::size_t first = scene.primitives.size();
  if (appearance.sleeves == SleeveLength::long_sleeves) {
    const double gap = appearance.sleeve_gap_m;
    scene.primitives.push_back(
        make_capsule(wrist_m, wrist_m + up_forearm * (gap + 0.02), 0.025, skin));
    scene.primitives.push_back(make_capsule(wrist_m + up_forearm * gap, elbow, 0.036, sleeve));
    scene.primitives.push_back(make_capsule(elbow, shoulder_m, 0.045, sleeve));
  } else {
    const cv::Vec3d mid_forearm = (wrist_m + elbow) * 0.5;
    scene.primitives.push_back(make_capsule(wrist_m, mid_forearm, 0.026, skin));
    scene.primitives.push_back(make_capsule(mid_forearm, elbow, 0.033, skin));
    scene.primitives.push_back(make_capsule(elbow, elbow + up_arm * 0.4, 0.037, skin));
    scene.primitives.push_back(make_capsule(elbow + up_arm * 0.3, shoulder_m, 0.05, sleeve));
  }
  for (std::size_t i = first; i < scene.primitives.size(); ++i) scene.primitives[i].moving = true;
  scene.shadow_casters.push_back({wrist_m, elbow, 0.034});
}

}  // namespace handgrid::sim
