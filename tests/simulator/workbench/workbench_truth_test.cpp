// The simulated workbench as a whole: in the frames of a simulated recording, the truth that
// truth.csv reports lands on the skin of the right hand in both camera views.
#include "algorithms/geometry/camera_model.hpp"
#include "simulator/motion/subject_style.hpp"
#include "simulator/motion/worker_motion.hpp"
#include "simulator/render/camera_rig.hpp"
#include "simulator/render/renderer.hpp"

#include <gtest/gtest.h>

namespace handgrid::sim {
namespace {

struct Hits {
  int own_hand = 0;  // the truth pixel shows the skin of the hand it belongs to
  int samples = 0;
};

Hits truth_hits(std::uint64_t seed, int rig_index) {
  const WorkbenchLayout layout;
  const RigCalibration rig = make_rig(rig_variant(rig_index));
  RenderOptions options = render_options_for_recording(seed);
  options.motion_blur = false;
  const WorkbenchRenderer renderer(rig, layout, options);
  // 40 s of the task covers reaches, grasps, carrying and assembly of both hands.
  const auto frames = simulate_worker_for(layout, sample_subject(seed, 1), 40.0, 60.0, seed);
  Hits hits;
  for (std::size_t i = 0; i < frames.size(); i += 150) {
    const auto views = renderer.render(frames[i], nullptr, static_cast<std::int64_t>(i));
    for (std::size_t cam = 0; cam < views.size(); ++cam) {
      for (const auto& [hand, label] : {std::pair{&frames[i].left, PixelLabel::left_hand},
                                        std::pair{&frames[i].right, PixelLabel::right_hand}}) {
        if (!hand->present) continue;
        const cv::Point2d pixel = project(rig.cameras[cam], hand->palm_m);
        const cv::Point p(cvRound(pixel.x), cvRound(pixel.y));
        if (!cv::Rect(0, 0, rig.image_width, rig.image_height).contains(p)) continue;
        ++hits.samples;
        if (views[cam].label.at<std::uint8_t>(p) == static_cast<std::uint8_t>(label)) {
          ++hits.own_hand;
        }
      }
    }
  }
  return hits;
}

// Occlusion by the other hand, a carried cube or the tower hides the palm centre now and then,
// as it would in a real recording; nine in ten samples must still show the hand's own skin.
TEST(WorkbenchTruth, TruthLandsOnTheHandsSkinInBothViews) {
  for (const auto& [seed, rig] : {std::pair{1, 0}, std::pair{2, 0}, std::pair{3, 3}}) {
    const Hits hits = truth_hits(seed, rig);
    ASSERT_GE(hits.samples, 50) << "seed " << seed;
    EXPECT_GE(hits.own_hand, hits.samples * 9 / 10)
        << "seed " << seed << " rig " << rig << ": " << hits.own_hand << " of " << hits.samples;
  }
}

}  // namespace
}  // namespace handgrid::sim
