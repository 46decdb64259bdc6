// Rendered views: labels where the hands are, skin-coloured hands, depth order, determinism, and
// image content that follows the WorkerFrame.
#include "simulator/render/renderer.hpp"

#include "algorithms/geometry/camera_model.hpp"
#include "simulator/render/camera_rig.hpp"
#include "simulator/render/material.hpp"
#include "simulator/render/render_options.hpp"

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace handgrid::sim {
namespace {

constexpr std::uint8_t kLeft = static_cast<std::uint8_t>(PixelLabel::left_hand);
constexpr std::uint8_t kRight = static_cast<std::uint8_t>(PixelLabel::right_hand);

WorkerFrame frame_without_hands() {
  WorkerFrame frame;
  frame.t_us = 2'000'000;
  frame.left.present = false;
  frame.right.present = false;
  return frame;
}

HandState hand_at(const cv::Vec3d& palm_m, double grasp, double pinch, double yaw_rad = 0.0) {
  HandState hand;
  hand.palm_m = palm_m;
  hand.grasp = grasp;
  hand.pinch = pinch;
  hand.yaw_rad = yaw_rad;
  return hand;
}

WorkbenchRenderer make_renderer(const RenderOptions& options = RenderOptions{}) {
  return WorkbenchRenderer(make_rig(RigOptions{}), WorkbenchLayout{}, options);
}

int count_label(const cv::Mat& label, std::uint8_t value) {
  cv::Mat mask = label == value;
  return cv::countNonZero(mask);
}

// Mean colour of the pixels around px that carry the given label, as OpenCV HSV.
cv::Vec3b mean_hsv_of_label(const RenderedView& view, cv::Point px, std::uint8_t value) {
  cv::Vec3d sum(0, 0, 0);
  int n = 0;
  for (int dv = -2; dv <= 2; ++dv) {
    for (int du = -2; du <= 2; ++du) {
      const cv::Point p(px.x + du, px.y + dv);
      if (p.x < 0 || p.y < 0 || p.x >= view.bgr.cols || p.y >= view.bgr.rows) continue;
      if (view.label.at<std::uint8_t>(p) != value) continue;
      const cv::Vec3b c = view.bgr.at<cv::Vec3b>(p);
      sum += cv::Vec3d(c[0], c[1], c[2]);
      ++n;
    }
  }
  cv::Mat bgr(1, 1, CV_8UC3, cv::Scalar(sum[0] / n, sum[1] / n, sum[2] / n)), hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  return hsv.at<cv::Vec3b>(0, 0);
}

TEST(RenderSkinTones, PresetsLieInTheTypicalSkinHueSaturationRange) {
  for (const SkinTone tone : kAllSkinTones) {
    const cv::Vec3d rgb = skin_albedo_srgb(tone);
    cv::Mat bgr(1, 1, CV_8UC3, cv::Scalar(rgb[2], rgb[1], rgb[0])), hsv;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    const cv::Vec3b h = hsv.at<cv::Vec3b>(0, 0);
    EXPECT_LE(h[0], 25) << skin_tone_name(tone);
    EXPECT_GE(h[1], 40) << skin_tone_name(tone);
    EXPECT_LE(h[1], 180) << skin_tone_name(tone);
  }
}

TEST(RenderSkinTones, RecordingsCoverEverySkinToneAndBothSleeveLengths) {
  std::set<SkinTone> tones;
  std::set<SleeveLength> sleeves;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const RenderOptions options = render_options_for_recording(seed);
    EXPECT_EQ(options.seed, seed);
    tones.insert(options.skin_tone);
    sleeves.insert(options.sleeves);
  }
  EXPECT_EQ(tones.size(), kAllSkinTones.size());
  EXPECT_EQ(sleeves.size(), 2u);
}

TEST(RenderWorkbench, PalmCentreShowsItsOwnHandInSkinColourInBothViews) {
  const RigCalibration rig = make_rig(RigOptions{});
  // Spread over the volume, clear of the tower, the slide and the bolt box.
  const std::vector<cv::Vec3d> left_positions = {{0.45, -0.05, 0.08}, {0.62, 0.12, 0.15},
                                                 {0.55, 0.3, 0.22},   {0.7, -0.02, 0.04},
                                                 {0.4, 0.2, 0.12},    {0.65, 0.35, 0.06}};
  const std::vector<cv::Vec3d> right_positions = {{1.05, -0.05, 0.08}, {1.2, 0.05, 0.15},
                                                  {1.0, 0.3, 0.22},    {1.3, -0.02, 0.05},
                                                  {0.95, 0.0, 0.25},   {1.1, 0.12, 0.1}};
  const std::vector<std::pair<double, double>> shapes = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}};
  int case_index = 0;
  for (const SkinTone tone : kAllSkinTones) {
    RenderOptions options;
    options.skin_tone = tone;
    const WorkbenchRenderer renderer = make_renderer(options);
    for (const auto& [grasp, pinch] : shapes) {
      for (const bool right : {false, true}) {
        const auto& positions = right ? right_positions : left_positions;
        const cv::Vec3d palm = positions[static_cast<std::size_t>(case_index) % positions.size()];
        WorkerFrame frame = frame_without_hands();
        (right ? frame.right : frame.left) = hand_at(palm, grasp, pinch, right ? 0.3 : -0.3);
        const std::vector<RenderedView> views = renderer.render(frame, nullptr, case_index);
        ASSERT_EQ(views.size(), 2u);
        const std::uint8_t own = right ? kRight : kLeft;
        for (std::size_t c = 0; c < views.size(); ++c) {
          const cv::Point px(project(rig.cameras[c], palm));
          const std::string what = "tone " + std::string(skin_tone_name(tone)) + " grasp " +
                                   std::to_string(grasp) + " pinch " + std::to_string(pinch) +
                                   (right ? " right" : " left") + " cam" + std::to_string(c);
          ASSERT_EQ(views[c].label.at<std::uint8_t>(px), own) << what;
          const cv::Vec3b hsv = mean_hsv_of_label(views[c], px, own);
          EXPECT_TRUE(hsv[0] <= 25 || hsv[0] >= 170) << what << " hue " << int(hsv[0]);
          EXPECT_GE(hsv[1], 30) << what << " saturation " << int(hsv[1]);
        }
      }
      ++case_index;
    }
  }
}

TEST(RenderWorkbench, AbsentHandLeavesNoSkinLabel) {
  const WorkbenchRenderer renderer = make_renderer();
  WorkerFrame frame = frame_without_hands();
  for (const RenderedView& view : renderer.render(frame, nullptr, 0)) {
    EXPECT_EQ(count_label(view.label, kLeft), 0);
    EXPECT_EQ(count_label(view.label, kRight), 0);
  }
  frame.right = hand_at({1.05, 0.05, 0.1}, 0.0, 0.0);
  for (const RenderedView& view : renderer.render(frame, nullptr, 0)) {
    EXPECT_EQ(count_label(view.label, kLeft), 0);
    EXPECT_GT(count_label(view.label, kRight), 300);
  }
}

TEST(RenderWorkbench, TowerShowsMoreCubeColourAsItGrows) {
  const WorkbenchRenderer renderer = make_renderer();
  const WorkbenchLayout layout;
  const CameraCalibration& front = renderer.rig().cameras[0];
  const cv::Vec3d base = layout.tower_base_m;
  cv::Rect region;
  for (const double z : {0.0, 0.012 + layout.cube_side_m * layout.cubes_per_tower}) {
    for (const double dx : {-0.03, 0.03}) {
      for (const double dy : {-0.03, 0.03}) {
        const cv::Point px(project(front, base + cv::Vec3d(dx, dy, z)));
        region = region.area() == 0 ? cv::Rect(px, cv::Size(1, 1))
                                    : region | cv::Rect(px, cv::Size(1, 1));
      }
    }
  }
  int previous_count = -1;
  for (int cubes = 0; cubes <= layout.cubes_per_tower; cubes += 2) {
    WorkerFrame frame = frame_without_hands();
    frame.tower_cubes = cubes;
    const RenderedView view = renderer.render(frame, nullptr, 0)[0];
    cv::Mat hsv;
    cv::cvtColor(view.bgr(region), hsv, cv::COLOR_BGR2HSV);
    int colourful = 0;
    for (int v = 0; v < hsv.rows; ++v) {
      for (int u = 0; u < hsv.cols; ++u) {
        const cv::Vec3b h = hsv.at<cv::Vec3b>(v, u);
        if (view.label(region).at<std::uint8_t>(v, u) == 0 && h[1] > 100 && h[2] > 40) ++colourful;
      }
    }
    EXPECT_GT(colourful, previous_count + (cubes == 0 ? 0 : 100)) << cubes << " cubes";
    previous_count = colourful;
  }
}

TEST(RenderWorkbench, HandInFrontOfTheTowerOccludesItInTheFrontView) {
  const WorkbenchRenderer renderer = make_renderer();
  const WorkbenchLayout layout;
  const CameraCalibration& front = renderer.rig().cameras[0];
  const cv::Vec3d tower_point = layout.tower_base_m + cv::Vec3d(0.0, 0.0, 0.08);
  const cv::Vec3d towards_camera = cv::normalize(camera_centre_m(front) - tower_point);
  WorkerFrame frame = frame_without_hands();
  frame.tower_cubes = layout.cubes_per_tower;
  const cv::Point px(project(front, tower_point));
  EXPECT_EQ(renderer.render(frame, nullptr, 0)[0].label.at<std::uint8_t>(px), 0);
  frame.right = hand_at(tower_point + towards_camera * 0.14, 0.4, 0.0);
  EXPECT_EQ(renderer.render(frame, nullptr, 0)[0].label.at<std::uint8_t>(px), kRight);
}

TEST(RenderWorkbench, DeterministicForASeedWithNoiseThatChangesPerFrame) {
  WorkerFrame frame = frame_without_hands();
  frame.left = hand_at({0.6, 0.05, 0.1}, 0.2, 0.0);
  frame.tower_cubes = 2;
  const WorkbenchRenderer renderer = make_renderer();
  const std::vector<RenderedView> a = renderer.render(frame, nullptr, 5);
  const std::vector<RenderedView> b = make_renderer().render(frame, nullptr, 5);
  const std::vector<RenderedView> next = renderer.render(frame, nullptr, 6);
  RenderOptions other_seed;
  other_seed.seed = 99;
  const std::vector<RenderedView> reseeded = make_renderer(other_seed).render(frame, nullptr, 5);
  for (std::size_t c = 0; c < a.size(); ++c) {
    EXPECT_EQ(cv::norm(a[c].bgr, b[c].bgr, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(a[c].label, next[c].label, cv::NORM_INF), 0.0);
    cv::Mat difference;
    cv::absdiff(a[c].bgr, next[c].bgr, difference);
    const cv::Scalar mean_difference = cv::mean(difference);
    EXPECT_GT(mean_difference[0], 1.0);  // read noise of a few DN on every pixel
    EXPECT_LT(mean_difference[0], 8.0);
    EXPECT_GT(cv::norm(a[c].bgr, reseeded[c].bgr, cv::NORM_L1), 0.0);
  }
}

TEST(RenderWorkbench, GraspChangesTheHandSilhouette) {
  const WorkbenchRenderer renderer = make_renderer();
  WorkerFrame frame = frame_without_hands();
  frame.left = hand_at({0.6, 0.1, 0.12}, 0.0, 0.0);
  const cv::Mat open = renderer.render(frame, nullptr, 0)[0].label == kLeft;
  frame.left.grasp = 1.0;
  const cv::Mat fist = renderer.render(frame, nullptr, 0)[0].label == kLeft;
  const int open_pixels = cv::countNonZero(open), fist_pixels = cv::countNonZero(fist);
  EXPECT_LT(fist_pixels, 0.85 * open_pixels);
  const cv::Rect open_box = cv::boundingRect(open), fist_box = cv::boundingRect(fist);
  EXPECT_GT(open_box.height - fist_box.height, 5);
}

TEST(RenderWorkbench, SleevesLeaveWristSkinAndShortSleevesShowTheForearm) {
  WorkerFrame frame = frame_without_hands();
  frame.left = hand_at({0.6, 0.05, 0.1}, 0.0, 0.0);
  frame.right = hand_at({1.1, 0.05, 0.1}, 0.0, 0.0);
  constexpr std::uint8_t kOtherSkin = static_cast<std::uint8_t>(PixelLabel::other_skin);
  constexpr std::uint8_t kClothing = static_cast<std::uint8_t>(PixelLabel::clothing);
  RenderOptions long_sleeves;
  long_sleeves.sleeve_gap_m = 0.06;
  RenderOptions short_sleeves;
  short_sleeves.sleeves = SleeveLength::short_sleeves;
  const RenderedView with_long = make_renderer(long_sleeves).render(frame, nullptr, 0)[1];
  const RenderedView with_short = make_renderer(short_sleeves).render(frame, nullptr, 0)[1];
  EXPECT_GT(count_label(with_long.label, kClothing), 5000);
  EXPECT_GT(count_label(with_short.label, kOtherSkin),
            count_label(with_long.label, kOtherSkin) + 1000);
}

TEST(RenderWorkbench, MotionBlurSmearsOnlyAroundTheMovingHand) {
  const WorkbenchRenderer renderer = make_renderer();
  WorkerFrame frame = frame_without_hands();
  frame.t_us = 1'000'000;
  frame.right = hand_at({1.05, 0.1, 0.12}, 0.3, 0.0);
  WorkerFrame previous = frame;
  previous.t_us = frame.t_us - 16'667;
  previous.right.palm_m -= cv::Vec3d(0.02, 0.0, 0.0);  // 1.2 m/s along x
  const RenderedView sharp = renderer.render(frame, nullptr, 3)[0];
  const RenderedView blurred = renderer.render(frame, &previous, 3)[0];
  EXPECT_EQ(cv::norm(sharp.label, blurred.label, cv::NORM_INF), 0.0);
  cv::Mat difference;
  cv::absdiff(sharp.bgr, blurred.bgr, difference);
  cv::cvtColor(difference, difference, cv::COLOR_BGR2GRAY);
  const cv::Mat changed = difference > 0;
  ASSERT_GT(cv::countNonZero(changed), 100);
  cv::Rect arm = cv::boundingRect(sharp.label == kRight);
  arm |= cv::boundingRect(sharp.label == static_cast<std::uint8_t>(PixelLabel::other_skin));
  arm |= cv::boundingRect(sharp.label == static_cast<std::uint8_t>(PixelLabel::clothing));
  const cv::Rect around(arm.x - 40, arm.y - 40, arm.width + 80, arm.height + 80);
  cv::Mat outside = changed.clone();
  outside(around & cv::Rect(0, 0, outside.cols, outside.rows)).setTo(0);
  EXPECT_EQ(cv::countNonZero(outside), 0);
}

TEST(RenderWorkbench, LightingDriftsByAFewPercent) {
  RenderOptions options;
  options.read_noise_dn = 0.0;
  options.shot_noise_gain_dn = 0.0;
  const WorkbenchRenderer renderer = make_renderer(options);
  WorkerFrame frame = frame_without_hands();
  double lowest = 1e9, highest = 0.0;
  for (int i = 0; i < 8; ++i) {
    frame.t_us = static_cast<std::int64_t>(i) * 6'000'000;
    const double mean = cv::mean(renderer.render(frame, nullptr, i)[0].bgr)[1];
    lowest = std::min(lowest, mean);
    highest = std::max(highest, mean);
  }
  EXPECT_GT(highest / lowest, 1.01);
  EXPECT_LT(highest / lowest, 1.1);
}

TEST(RenderWorkbench, DeskAndWallsAreNotSkinColoured) {
  const WorkbenchRenderer renderer = make_renderer();
  const std::vector<RenderedView> views = renderer.render(frame_without_hands(), nullptr, 0);
  for (std::size_t c = 0; c < views.size(); ++c) {
    const RenderedView& view = views[c];
    cv::Mat hsv;
    cv::cvtColor(view.bgr, hsv, cv::COLOR_BGR2HSV);
    cv::Mat blurred;
    cv::blur(hsv, blurred, cv::Size(5, 5));
    const cv::Point desk(project(renderer.rig().cameras[c], {0.65, 0.25, 0.0}));
    EXPECT_LT(blurred.at<cv::Vec3b>(desk)[1], 40) << "desk, cam" << c;
    // The top corners look past the desk at the walls: grey or faintly beige.
    EXPECT_LT(blurred.at<cv::Vec3b>(10, 10)[1], 60) << "wall, cam" << c;
    EXPECT_LT(blurred.at<cv::Vec3b>(10, 629)[1], 60) << "wall, cam" << c;
  }
}

}  // namespace
}  // namespace handgrid::sim
