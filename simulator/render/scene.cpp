// Scene content. Colours are R, G, B sRGB picked from photographs of such objects; sizes in metres.
#include "simulator/render/scene.hpp"

#include "simulator/render/arm_model.hpp"
#include "simulator/render/hand_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace handgrid::sim {

namespace {

// Rotation whose rows are the given orthonormal axes.
cv::Matx33d axes_from_rows(const cv::Vec3d& x, const cv::Vec3d& y, const cv::Vec3d& z) {
  return {x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]};
}

cv::Matx33d yaw_axes(double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return axes_from_rows({c, s, 0.0}, {-s, c, 0.0}, {0.0, 0.0, 1.0});
}

// Small deterministic jitter so stacked cubes and scattered bolts do not look machine-placed.
double jitter(int index, int salt) {
  std::uint32_t h = static_cast<std::uint32_t>(index) * 747796405u +
                    static_cast<std::uint32_t>(salt) * 2891336453u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  return static_cast<double>(h & 0xFFFF) / 32767.5 - 1.0;
}

void add_chain(const std::vector<cv::Vec3d>& points_m, double radius_m, int material,
               SceneGeometry& scene) {
  for (std::size_t i = 0; i + 1 < points_m.size(); ++i) {
    scene.primitives.push_back(make_capsule(points_m[i], points_m[i + 1], radius_m, material));
  }
}

}  // namespace

cv::Vec3d cube_srgb(int cube_index) {
  static const std::array<cv::Vec3d, 6> kCubes = {{
      {38, 78, 160},    // blue
      {172, 38, 36},    // red
      {222, 182, 38},   // yellow
      {204, 164, 114},  // natural wood
      {46, 128, 68},    // green
      {30, 110, 150},   // teal blue
  }};
  return kCubes[static_cast<std::size_t>(cube_index) % kCubes.size()];
}

WorkbenchScene::WorkbenchScene(const WorkbenchLayout& layout, const RenderOptions& options)
    : layout_(layout), options_(options) {
  add_room_and_desk(fixed_);
  add_tower_board(fixed_);
  add_cube_slide(fixed_);
  add_bolt_box(fixed_);
  add_clutter(fixed_);
  Material skin = make_material(skin_albedo_srgb(options_.skin_tone), SurfaceKind::skin,
                                PixelLabel::other_skin, 0.05f);
  skin.shininess = 12.0f;
  skin_material_ = fixed_.add_material(skin);
  sleeve_material_ = fixed_.add_material(
      make_material(options_.shirt_srgb, SurfaceKind::fabric, PixelLabel::clothing));
  add_torso(fixed_);
}

void WorkbenchScene::add_room_and_desk(SceneGeometry& scene) const {
  const int walls = scene.add_material(make_material({196, 198, 201}, SurfaceKind::wall));  // -x
  scene.add_material(make_material({214, 208, 196}, SurfaceKind::wall));                    // +x
  scene.add_material(make_material({212, 202, 184}, SurfaceKind::wall));  // -y, behind the worker
  scene.add_material(make_material({222, 222, 218}, SurfaceKind::wall));  // +y
  scene.add_material(make_material({104, 102, 98}, SurfaceKind::laminate));  // floor
  scene.add_material(make_material({236, 236, 232}, SurfaceKind::wall));     // ceiling
  scene.primitives.push_back(make_room({{-0.9, -1.7, -0.75}, {3.2, 2.6, 2.3}}, walls));

  const int laminate = scene.add_material(make_material({186, 188, 184}, SurfaceKind::laminate));
  const int frame = scene.add_material(
      make_material({84, 86, 92}, SurfaceKind::metal, PixelLabel::background, 0.25f));
  const double w = layout_.desk_width_m, d = layout_.desk_depth_m;
  scene.primitives.push_back(make_axis_box({{0.0, 0.0, -0.03}, {w, d, 0.0}}, laminate));
  for (const double x : {0.04, w - 0.04}) {
    for (const double y : {0.04, d - 0.04}) {
      scene.primitives.push_back(
          make_axis_box({{x - 0.025, y - 0.025, -0.75}, {x + 0.025, y + 0.025, -0.03}}, frame));
    }
  }
}

void WorkbenchScene::add_tower_board(SceneGeometry& scene) const {
  const int board = scene.add_material(make_material({62, 70, 68}, SurfaceKind::plain));
  const cv::Vec3d c = layout_.tower_base_m;
  scene.primitives.push_back(
      make_axis_box({{c[0] - 0.08, c[1] - 0.08, 0.0}, {c[0] + 0.08, c[1] + 0.08, 0.012}}, board));
}

void WorkbenchScene::add_cube_slide(SceneGeometry& scene) const {
  const int aluminium = scene.add_material(
      make_material({150, 153, 158}, SurfaceKind::metal, PixelLabel::background, 0.35f));
  const cv::Vec3d along = cv::normalize(layout_.slide_direction);
  const double incline = 0.21;
  const cv::Vec3d up_slide = along * std::cos(incline) + cv::Vec3d(0, 0, 1) * std::sin(incline);
  const cv::Vec3d across = cv::normalize(cv::Vec3d(0, 0, 1).cross(along));
  const cv::Vec3d normal = up_slide.cross(across);  // out of the slide bed, upward
  const cv::Matx33d axes = axes_from_rows(across, up_slide, normal);
  const double half = layout_.cube_side_m * 0.5;
  const double length = 0.36;
  const cv::Vec3d front = layout_.slide_front_cube_m - up_slide * (half + 0.012);
  const cv::Vec3d bed_centre = front + up_slide * (length * 0.5) - normal * (half + 0.003);
  scene.primitives.push_back(
      make_box(bed_centre, axes, {half + 0.004, length * 0.5, 0.003}, aluminium));
  for (const double side : {-1.0, 1.0}) {
    scene.primitives.push_back(
        make_box(bed_centre + across * (side * (half + 0.008)) + normal * 0.006, axes,
                 {0.004, length * 0.5, 0.01}, aluminium));
  }
  scene.primitives.push_back(make_box(front - up_slide * 0.004 - normal * (half - 0.01), axes,
                                      {half + 0.012, 0.004, 0.014}, aluminium));
  const cv::Vec3d back_end = front + up_slide * length - normal * (half + 0.006);
  for (const double side : {-1.0, 1.0}) {
    const cv::Vec3d foot = back_end + across * (side * half);
    scene.primitives.push_back(make_capsule({foot[0], foot[1], 0.0}, foot, 0.006, aluminium));
  }
}

void WorkbenchScene::add_bolt_box(SceneGeometry& scene) const {
  const int plastic = scene.add_material(
      make_material({46, 58, 84}, SurfaceKind::plain, PixelLabel::background, 0.12f));
  const int steel = scene.add_material(
      make_material({168, 168, 172}, SurfaceKind::metal, PixelLabel::background, 0.6f));
  const Box& b = layout_.bolt_box;
  constexpr double wall = 0.005;
  scene.primitives.push_back(
      make_axis_box({b.min_m, {b.max_m[0], b.max_m[1], b.min_m[2] + wall}}, plastic));
  scene.primitives.push_back(
      make_axis_box({b.min_m, {b.min_m[0] + wall, b.max_m[1], b.max_m[2]}}, plastic));
  scene.primitives.push_back(
      make_axis_box({{b.max_m[0] - wall, b.min_m[1], b.min_m[2]}, b.max_m}, plastic));
  scene.primitives.push_back(
      make_axis_box({b.min_m, {b.max_m[0], b.min_m[1] + wall, b.max_m[2]}}, plastic));
  scene.primitives.push_back(
      make_axis_box({{b.min_m[0], b.max_m[1] - wall, b.min_m[2]}, b.max_m}, plastic));
  const cv::Vec3d inner_size = b.max_m - b.min_m - cv::Vec3d(4 * wall, 4 * wall, 0.0);
  for (int i = 0; i < 16; ++i) {
    const cv::Vec3d centre(b.min_m[0] + 2 * wall + inner_size[0] * (0.5 + 0.5 * jitter(i, 1)),
                           b.min_m[1] + 2 * wall + inner_size[1] * (0.5 + 0.5 * jitter(i, 2)),
                           b.min_m[2] + wall + 0.005 + 0.004 * (i % 3));
    const double yaw = 3.14159 * jitter(i, 3);
    const cv::Vec3d shank(0.014 * std::cos(yaw), 0.014 * std::sin(yaw), 0.002 * jitter(i, 4));
    scene.primitives.push_back(make_capsule(centre - shank, centre + shank, 0.0035, steel));
    scene.primitives.push_back(
        make_box(centre + shank * 1.15, yaw_axes(yaw), {0.003, 0.0065, 0.0055}, steel));
  }
}

void WorkbenchScene::add_clutter(SceneGeometry& scene) const {
  const int keyboard = scene.add_material(
      make_material({40, 41, 45}, SurfaceKind::plain, PixelLabel::background, 0.1f));
  const int keys = scene.add_material(make_material({58, 59, 64}, SurfaceKind::plain));
  scene.primitives.push_back(make_axis_box({{0.93, 0.56, 0.0}, {1.38, 0.72, 0.022}}, keyboard));
  for (int row = 0; row < 5; ++row) {
    const double y = 0.575 + row * 0.026;
    scene.primitives.push_back(make_axis_box({{0.95, y, 0.022}, {1.36, y + 0.021, 0.028}}, keys));
  }

  const int handle = scene.add_material(
      make_material({206, 170, 36}, SurfaceKind::plain, PixelLabel::background, 0.2f));
  const int grip = scene.add_material(make_material({30, 30, 32}, SurfaceKind::plain));
  const int steel = scene.add_material(
      make_material({170, 170, 175}, SurfaceKind::metal, PixelLabel::background, 0.6f));
  scene.primitives.push_back(
      make_capsule({0.58, 0.42, 0.013}, {0.66, 0.444, 0.013}, 0.013, handle));
  scene.primitives.push_back(
      make_capsule({0.66, 0.444, 0.013}, {0.69, 0.453, 0.011}, 0.0115, grip));
  scene.primitives.push_back(
      make_capsule({0.69, 0.453, 0.011}, {0.8, 0.486, 0.004}, 0.0035, steel));

  const int black_cable = scene.add_material(make_material({22, 22, 24}, SurfaceKind::plain));
  const int grey_cable = scene.add_material(make_material({120, 122, 126}, SurfaceKind::plain));
  std::vector<cv::Vec3d> cable;
  for (int i = 0; i <= 10; ++i) {
    const double s = i / 10.0;
    cable.push_back({1.12 - 0.25 * s + 0.04 * std::sin(9.0 * s), 0.72 + 0.18 * s, 0.004});
  }
  cable.push_back({0.85, 0.91, -0.2});
  add_chain(cable, 0.0035, black_cable, scene);
  std::vector<cv::Vec3d> camera_cable;
  for (int i = 0; i <= 10; ++i) {
    const double s = i / 10.0;
    camera_cable.push_back({1.75 - 0.5 * s, 0.83 + 0.05 * std::sin(7.0 * s), 0.003});
  }
  add_chain(camera_cable, 0.003, grey_cable, scene);
}

void WorkbenchScene::add_torso(SceneGeometry& scene) const {
  const double x = layout_.worker_x_m, y = layout_.worker_shoulder_y_m;
  const double z = layout_.worker_shoulder_z_m, half = layout_.shoulder_half_width_m;
  const int shirt = sleeve_material_;
  const int trousers = scene.add_material(
      make_material(options_.trousers_srgb, SurfaceKind::fabric, PixelLabel::clothing));
  const int hair = scene.add_material(make_material({44, 32, 26}, SurfaceKind::fabric));
  scene.primitives.push_back(
      make_ellipsoid({x, y - 0.06, z - 0.27}, cv::Matx33d::eye(), {0.175, 0.115, 0.33}, shirt));
  scene.primitives.push_back(
      make_capsule({x - half, y - 0.02, z - 0.01}, {x + half, y - 0.02, z - 0.01}, 0.055, shirt));
  scene.primitives.push_back(
      make_capsule({x, y - 0.05, z}, {x, y - 0.05, z + 0.13}, 0.052, skin_material_));
  scene.primitives.push_back(make_ellipsoid({x, y - 0.03, z + 0.24}, cv::Matx33d::eye(),
                                            {0.075, 0.095, 0.11}, skin_material_));
  scene.primitives.push_back(
      make_ellipsoid({x, y - 0.055, z + 0.262}, cv::Matx33d::eye(), {0.081, 0.1, 0.104}, hair));
  for (const double side : {-1.0, 1.0}) {
    const cv::Vec3d hip(x + side * 0.1, y - 0.08, -0.16);
    const cv::Vec3d knee(x + side * 0.12, 0.08, -0.13);
    scene.primitives.push_back(make_capsule(hip, knee, 0.075, trousers));
    scene.primitives.push_back(
        make_capsule(knee, {knee[0], knee[1] + 0.04, -0.7}, 0.055, trousers));
  }
}

void WorkbenchScene::add_cubes(const WorkerFrame& frame, SceneGeometry& scene) const {
  const int total = layout_.cubes_per_tower;
  const int on_tower = std::clamp(frame.tower_cubes, 0, total);
  const bool carried = frame.cube_in_hand > 0 && frame.right.present && on_tower < total;
  const double side = layout_.cube_side_m;
  const cv::Vec3d half(side * 0.5, side * 0.5, side * 0.5);
  auto cube_material = [&](int index) {
    const cv::Vec3d colour = cube_srgb(index);
    const bool wood = index % 6 == 3;
    return scene.add_material(make_material(colour, wood ? SurfaceKind::wood : SurfaceKind::plain,
                                            PixelLabel::background, wood ? 0.04f : 0.12f));
  };

  const cv::Vec3d base = layout_.tower_base_m + cv::Vec3d(0.0, 0.0, 0.012);
  for (int i = 0; i < on_tower; ++i) {
    const cv::Vec3d centre =
        base + cv::Vec3d(0.002 * jitter(i, 7), 0.002 * jitter(i, 8), side * (i + 0.5));
    scene.primitives.push_back(
        make_box(centre, yaw_axes(0.05 * jitter(i, 9)), half, cube_material(i)));
    scene.shadow_casters.push_back({centre, centre, side * 0.55});
  }

  const cv::Vec3d along = cv::normalize(layout_.slide_direction);
  const double incline = 0.21;
  const cv::Vec3d up_slide = along * std::cos(incline) + cv::Vec3d(0, 0, 1) * std::sin(incline);
  const cv::Vec3d across = cv::normalize(cv::Vec3d(0, 0, 1).cross(along));
  const cv::Matx33d slide_axes = axes_from_rows(across, up_slide, across.cross(up_slide));
  const int first_on_slide = on_tower + (carried ? 1 : 0);
  for (int i = first_on_slide; i < total; ++i) {
    const cv::Vec3d centre =
        layout_.slide_front_cube_m + up_slide * ((side + 0.002) * (i - first_on_slide));
    scene.primitives.push_back(make_box(centre, slide_axes, half, cube_material(i)));
  }

  if (carried) {
    const HandPose pose = hand_pose(frame.right, Handedness::right);
    const HandAxes& a = pose.axes;
    scene.primitives.push_back(make_box(pose.held_cube_centre_m,
                                        axes_from_rows(a.lateral, a.forward, a.back), half,
                                        cube_material(on_tower)));
    scene.primitives.back().moving = true;
    scene.shadow_casters.push_back({pose.held_cube_centre_m, pose.held_cube_centre_m, side * 0.55});
  }
}

void WorkbenchScene::add_worker_arms(const WorkerFrame& frame, SceneGeometry& scene) const {
  ArmAppearance arm;
  arm.skin_material = skin_material_;
  arm.sleeve_material = sleeve_material_;
  arm.sleeves = options_.sleeves;
  arm.sleeve_gap_m = options_.sleeve_gap_m;
  const cv::Vec3d skin = skin_albedo_srgb(options_.skin_tone);
  const double x = layout_.worker_x_m, half = layout_.shoulder_half_width_m;
  const cv::Vec3d shoulder_y_z(0.0, layout_.worker_shoulder_y_m, layout_.worker_shoulder_z_m);
  const std::array<std::pair<Handedness, const HandState*>, 2> hands = {
      {{Handedness::left, &frame.left}, {Handedness::right, &frame.right}}};
  for (const auto& [side, hand] : hands) {
    const cv::Vec3d shoulder =
        shoulder_y_z + cv::Vec3d(side == Handedness::left ? x - half : x + half, 0, 0);
    if (!hand->present) {
      add_arm(resting_wrist_m(shoulder), shoulder, side, arm, scene);
      continue;
    }
    const HandPose pose = hand_pose(*hand, side);
    add_hand(pose, side, skin, scene);
    add_arm(pose.wrist_m, shoulder, side, arm, scene);
  }
}

SceneGeometry WorkbenchScene::build(const WorkerFrame& frame) const {
  SceneGeometry scene = fixed_;
  add_cubes(frame, scene);
  add_worker_arms(frame, scene);
  return scene;
}

}  // namespace handgrid::sim
