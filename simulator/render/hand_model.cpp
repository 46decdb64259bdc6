// Hand geometry: proportions of an adult hand, joint flexion interpolated between open, fist and
// pinch shapes, the thumb placed by reaching for a target that depends on the grasp.
#include "simulator/render/hand_model.hpp"

#include "simulator/render/limb_ik.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::sim {

namespace {

const cv::Vec3d kPalmRadiiM{0.045, 0.04, 0.015};  // forward, lateral, back

struct FingerShape {
  double lateral_m;  // right hand: negative toward the thumb
  double knuckle_forward_m;
  std::array<double, 3> length_m;
  std::array<double, 3> radius_m;
  double splay_rad;  // spread of the open hand, positive toward the little finger
};

constexpr std::array<FingerShape, 4> kFingers = {{
    {-0.027, 0.037, {0.042, 0.025, 0.021}, {0.0095, 0.0088, 0.0082}, -0.10},
    {-0.009, 0.040, {0.047, 0.029, 0.023}, {0.0098, 0.0090, 0.0084}, 0.0},
    {0.010, 0.038, {0.043, 0.027, 0.022}, {0.0092, 0.0085, 0.0080}, 0.08},
    {0.027, 0.032, {0.034, 0.020, 0.019}, {0.0082, 0.0076, 0.0072}, 0.17},
}};

using JointAngles = std::array<double, 3>;  // knuckle, middle, end joint flexion
constexpr JointAngles kOpenFlexion{0.12, 0.15, 0.08};
constexpr JointAngles kFistFlexion{1.45, 1.65, 1.0};
constexpr JointAngles kPinchIndexFlexion{0.75, 0.55, 0.3};
constexpr JointAngles kPinchOtherFlexion{1.2, 1.4, 0.8};

constexpr std::array<double, 3> kThumbLengthM{0.045, 0.032, 0.027};
constexpr std::array<double, 3> kThumbRadiusM{0.0125, 0.0105, 0.0095};

cv::Vec3d lerp(const cv::Vec3d& a, const cv::Vec3d& b, double w) { return a + (b - a) * w; }
double lerp(double a, double b, double w) { return a + (b - a) * w; }

}  // namespace

HandAxes hand_axes(const HandState& hand) {
  const double sy = std::sin(hand.yaw_rad), cy = std::cos(hand.yaw_rad);
  const double sp = std::sin(hand.pitch_rad), cp = std::cos(hand.pitch_rad);
  HandAxes axes;
  axes.forward = {-sy * cp, cy * cp, sp};
  axes.lateral = {cy, sy, 0.0};
  axes.back = axes.lateral.cross(axes.forward);
  return axes;
}

HandPose hand_pose(const HandState& hand, Handedness side) {
  const HandAxes axes = hand_axes(hand);
  const double mirror = side == Handedness::right ? 1.0 : -1.0;
  const double grasp = std::clamp(hand.grasp, 0.0, 1.0);
  const double pinch = std::clamp(hand.pinch, 0.0, 1.0);
  const cv::Vec3d& f = axes.forward;
  const cv::Vec3d lateral = axes.lateral * mirror;  // toward the little finger of this hand
  const cv::Vec3d& back = axes.back;

  HandPose pose;
  pose.axes = axes;
  pose.palm_m = hand.palm_m;
  pose.wrist_m = hand.palm_m - f * 0.05;

  for (std::size_t i = 0; i < kFingers.size(); ++i) {
    const FingerShape& shape = kFingers[i];
    const JointAngles& pinch_shape = i == 0 ? kPinchIndexFlexion : kPinchOtherFlexion;
    const double splay = shape.splay_rad * (1.0 - 0.8 * grasp);
    const cv::Vec3d finger_forward = f * std::cos(splay) + lateral * std::sin(splay);
    cv::Vec3d joint =
        hand.palm_m + f * shape.knuckle_forward_m + lateral * shape.lateral_m + back * 0.003;
    pose.fingers_m[i][0] = joint;
    double flexion = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
      const double closed = lerp(kFistFlexion[k], pinch_shape[k], pinch);
      flexion += lerp(kOpenFlexion[k], closed, grasp);
      const cv::Vec3d direction = finger_forward * std::cos(flexion) - back * std::sin(flexion);
      joint += direction * shape.length_m[k];
      pose.fingers_m[i][k + 1] = joint;
    }
  }

  // The thumb opposes: its base swings under the palm as the hand closes.
  const cv::Vec3d thumb_side = -lateral;
  const cv::Vec3d base = hand.palm_m - f * 0.028 + thumb_side * 0.030 - back * 0.004;
  const cv::Vec3d metacarpal_open = cv::normalize(f * 0.55 + thumb_side * 0.8 - back * 0.2);
  const cv::Vec3d metacarpal_closed = cv::normalize(f * 0.75 + thumb_side * 0.3 - back * 0.6);
  const cv::Vec3d metacarpal = cv::normalize(lerp(metacarpal_open, metacarpal_closed, grasp));
  const cv::Vec3d knuckle = base + metacarpal * kThumbLengthM[0];
  const double reach = kThumbLengthM[1] + kThumbLengthM[2];
  const cv::Vec3d open_tip =
      knuckle + cv::normalize(f * 0.75 + thumb_side * 0.6 - back * 0.1) * reach;
  const cv::Vec3d fist_tip =
      (pose.fingers_m[0][1] + pose.fingers_m[0][2]) * 0.5 - back * 0.018 + thumb_side * 0.004;
  const cv::Vec3d index_tip = pose.fingers_m[0][3];
  const cv::Vec3d pinch_tip =
      index_tip + cv::normalize(knuckle - index_tip) * (kFingers[0].radius_m[2] + kThumbRadiusM[2]);
  const cv::Vec3d target = lerp(open_tip, lerp(fist_tip, pinch_tip, pinch), grasp);
  const LimbJoints thumb = solve_two_segments(knuckle, target, kThumbLengthM[1], kThumbLengthM[2],
                                              thumb_side + back * 0.6);
  pose.thumb_m = {base, knuckle, thumb.middle_m, thumb.end_m};

  pose.held_cube_centre_m = hand.palm_m - back * 0.033 + f * 0.022;
  return pose;
}

void add_hand(const HandPose& pose, Handedness side, const cv::Vec3d& skin_srgb,
              SceneGeometry& scene) {
  const PixelLabel label =
      side == Handedness::left ? PixelLabel::left_hand : PixelLabel::right_hand;
  Material palm_skin = make_material(skin_srgb, SurfaceKind::skin, label, 0.06f);
  palm_skin.shininess = 12.0f;
  palm_skin.texture_origin_m = pose.palm_m;
  palm_skin.palm_normal = -pose.axes.back;
  Material finger_skin = palm_skin;
  finger_skin.joint_creases = true;
  const int palm_material = scene.add_material(palm_skin);
  const int finger_material = scene.add_material(finger_skin);

  const std::size_t first = scene.primitives.size();
  const HandAxes& a = pose.axes;
  const cv::Matx33d palm_axes(a.forward[0], a.forward[1], a.forward[2], a.lateral[0], a.lateral[1],
                              a.lateral[2], a.back[0], a.back[1], a.back[2]);
  scene.primitives.push_back(make_ellipsoid(pose.palm_m, palm_axes, kPalmRadiiM, palm_material));
  // Knuckle ridge: fills the palm out to the finger roots, as the real palm is squarer.
  scene.primitives.push_back(make_capsule(pose.fingers_m[0][0] - a.back * 0.002,
                                          pose.fingers_m[3][0] - a.back * 0.002, 0.0115,
                                          palm_material));
  scene.primitives.push_back(
      make_capsule(pose.palm_m - a.forward * 0.028, pose.wrist_m, 0.024, palm_material));
  for (std::size_t i = 0; i < kFingers.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      scene.primitives.push_back(make_capsule(pose.fingers_m[i][k], pose.fingers_m[i][k + 1],
                                              kFingers[i].radius_m[k], finger_material));
    }
  }
  for (std::size_t k = 0; k < 3; ++k) {
    scene.primitives.push_back(make_capsule(pose.thumb_m[k], pose.thumb_m[k + 1], kThumbRadiusM[k],
                                            k == 0 ? palm_material : finger_material));
  }
  for (std::size_t i = first; i < scene.primitives.size(); ++i) scene.primitives[i].moving = true;

  cv::Vec3d knuckles{}, tips{};
  for (const auto& finger : pose.fingers_m) {
    knuckles += finger[0] * 0.25;
    tips += (finger[2] + finger[3]) * 0.125;
  }
  scene.shadow_casters.push_back(
      {pose.palm_m - a.forward * 0.02, pose.palm_m + a.forward * 0.02, 0.03});
  scene.shadow_casters.push_back({knuckles, tips, 0.02});
  scene.shadow_casters.push_back({pose.thumb_m[1], pose.thumb_m[3], 0.011});
}

}  // namespace handgrid::sim
