// Learning the skin histogram: the projected hand region of a hand-computed case, the rejection
// of background colours inside the hand regions, and the learned model's segmentation of
// rendered frames it was not learned from, scored against the renderer's skin labels.
#include "algorithms/tracker/skin_calibration.hpp"
#include "simulator/motion/subject_style.hpp"
#include "simulator/motion/worker_motion.hpp"
#include "simulator/render/camera_rig.hpp"
#include "simulator/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace handgrid::tracker {
namespace {

TEST(HandRegionMask, DiscOfTheProjectedSphere) {
  CameraCalibration camera;  // at the origin looking along +z
  camera.K = cv::Matx33d(500, 0, 320, 0, 500, 240, 0, 0, 1);
  // 0.1 m at 1 m: the silhouette's tangent is 0.1 / sqrt(1 - 0.01), 50.25 px, drawn as 51.
  const cv::Mat mask = hand_region_mask(camera, {640, 480}, {{0, 0, 1}}, 0.1);
  EXPECT_EQ(mask.at<std::uint8_t>(240, 320), 255);
  EXPECT_EQ(mask.at<std::uint8_t>(240, 320 + 50), 255);
  EXPECT_EQ(mask.at<std::uint8_t>(240 - 50, 320), 255);
  EXPECT_EQ(mask.at<std::uint8_t>(240, 320 + 53), 0);
  EXPECT_EQ(mask.at<std::uint8_t>(240 + 40, 320 + 40), 0);  // 56.6 px from the centre
  // Behind the camera: nothing.
  EXPECT_EQ(cv::countNonZero(hand_region_mask(camera, {640, 480}, {{0, 0, -1}}, 0.1)), 0);
}

// The colour of a pixel as the model judges it.
float probability_of(const SkinModel& model, const cv::Vec3b& bgr) {
  const cv::Mat pixel(1, 1, CV_8UC3, cv::Scalar(bgr[0], bgr[1], bgr[2]));
  return model.back_project(pixel).at<float>(0, 0);
}

TEST(SkinHistogramLearner, DeskBetweenTheFingersIsRejected) {
  const cv::Vec3b skin{120, 160, 210}, desk{150, 175, 190}, wall{200, 210, 215};
  // Left half of the frame is the hand region: skin on its top half, desk below. The right half
  // is background: desk and wall.
  cv::Mat bgr(40, 80, CV_8UC3, cv::Scalar(desk[0], desk[1], desk[2]));
  bgr(cv::Rect(0, 0, 40, 20)).setTo(cv::Scalar(skin[0], skin[1], skin[2]));
  bgr(cv::Rect(40, 0, 40, 20)).setTo(cv::Scalar(wall[0], wall[1], wall[2]));
  cv::Mat hand(40, 80, CV_8U, cv::Scalar(0));
  hand(cv::Rect(0, 0, 40, 40)).setTo(255);
  const cv::Mat background = hand == 0;

  SkinCalibrationConfig config;
  config.smoothing_radius_bins = 0;
  SkinHistogramLearner learner(config);
  learner.add(bgr, hand, background);
  EXPECT_EQ(learner.hand_pixels(), 1600);
  EXPECT_EQ(learner.background_pixels(), 1600);
  const SkinModel model = learner.model();
  // Skin: half the hand region, never in the background: (0.5 - 2 * 0) / 0.5 = 1.
  EXPECT_FLOAT_EQ(probability_of(model, skin), 1.f);
  // Desk: half of each: 0.5 - 2 * 0.5 < 0, so 0. Wall never in a hand region: 0.
  EXPECT_FLOAT_EQ(probability_of(model, desk), 0.f);
  EXPECT_FLOAT_EQ(probability_of(model, wall), 0.f);
}

TEST(SkinHistogramLearner, NeedsBothSamples) {
  SkinHistogramLearner learner;
  EXPECT_THROW(learner.model(), std::runtime_error);
  const cv::Mat bgr(4, 4, CV_8UC3, cv::Scalar(120, 160, 210));
  const cv::Mat all(4, 4, CV_8U, cv::Scalar(255)), none(4, 4, CV_8U, cv::Scalar(0));
  learner.add(bgr, all, none);
  EXPECT_THROW(learner.model(), std::runtime_error);
  EXPECT_THROW(learner.add(bgr, cv::Mat(3, 4, CV_8U, cv::Scalar(0)), none), std::invalid_argument);
}

TEST(MaskOverlap, CountsAcrossFrames) {
  cv::Mat a(2, 2, CV_8U, cv::Scalar(0)), b(2, 2, CV_8U, cv::Scalar(0));
  a.at<std::uint8_t>(0, 0) = a.at<std::uint8_t>(0, 1) = 255;
  b.at<std::uint8_t>(0, 1) = b.at<std::uint8_t>(1, 1) = 1;
  MaskOverlap overlap;
  EXPECT_DOUBLE_EQ(overlap.iou(), 1.0);
  overlap.add(a, b);  // 1 shared of 3
  overlap.add(a, a);  // 2 of 2
  EXPECT_EQ(overlap.intersection_px(), 3);
  EXPECT_EQ(overlap.union_px(), 5);
  EXPECT_DOUBLE_EQ(overlap.iou(), 0.6);
}

// Every pixel the renderer labels skin: both hands, forearms and neck.
cv::Mat skin_labels(const sim::RenderedView& view) {
  return (view.label >= static_cast<int>(sim::PixelLabel::left_hand)) &
         (view.label <= static_cast<int>(sim::PixelLabel::other_skin));
}

// One skin tone, the darkest (the hardest to tell from shadowed wood), rendered at four frame
// pairs a second over four seconds; even frames teach, odd frames are held out. The hand regions
// come from the palm positions as handgrid calibrate-skin takes them from truth.csv.
TEST(SkinCalibration, LearnedModelSegmentsHeldOutFrames) {
  constexpr std::uint64_t kSeed = 31;
  const sim::WorkbenchLayout layout;
  const RigCalibration rig = sim::make_rig(sim::rig_variant(0));
  sim::RenderOptions options = sim::render_options_for_recording(kSeed);
  options.skin_tone = sim::SkinTone::type_vi;
  options.motion_blur = false;
  const sim::WorkbenchRenderer renderer(rig, layout, options);
  const std::vector<sim::WorkerFrame> frames =
      sim::simulate_worker_for(layout, sim::sample_subject(kSeed, 1), 4.0, 4.0, kSeed);
  ASSERT_GE(frames.size(), 12u);

  SkinHistogramLearner learner;
  const cv::Size size(rig.image_width, rig.image_height);
  std::vector<sim::RenderedView> held_out;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    std::vector<sim::RenderedView> views =
        renderer.render(frames[i], nullptr, static_cast<std::int64_t>(i));
    if (i % 2 == 1) {
      for (auto& view : views) held_out.push_back(std::move(view));
      continue;
    }
    std::vector<cv::Vec3d> palms;
    for (const sim::HandState* hand : {&frames[i].left, &frames[i].right}) {
      if (hand->present) palms.push_back(hand->palm_m);
    }
    for (std::size_t c = 0; c < views.size(); ++c) {
      const cv::Mat hand = hand_region_mask(rig.cameras[c], size, palms, 0.08);
      const cv::Mat margin = hand_region_mask(rig.cameras[c], size, palms, 0.16);
      learner.add(views[c].bgr, hand, margin == 0);
    }
  }
  const SkinModel learned = learner.model();
  MaskOverlap learned_overlap, default_overlap;
  for (const sim::RenderedView& view : held_out) {
    const cv::Mat truth = skin_labels(view);
    learned_overlap.add(learned.skin_mask(view.bgr, 0.4f), truth);
    default_overlap.add(SkinModel::default_model().skin_mask(view.bgr, 0.4f), truth);
  }
  std::printf("held-out IoU with the skin labels: learned %.3f, default %.3f\n",
              learned_overlap.iou(), default_overlap.iou());
  // Floor stated in docs/skin-model.md: measured 0.48 learned against 0.30 for the default
  // model, whose hue band also takes the natural-wood cube and the desk's warm patches.
  EXPECT_GE(learned_overlap.iou(), 0.40);
  EXPECT_GE(learned_overlap.iou(), default_overlap.iou() + 0.10);
}

}  // namespace
}  // namespace handgrid::tracker
