// The online decoder the daemon runs allocates nothing per frame once warmed up: every global
// operator new of this test binary is counted, while a simulated subject's both palms go
// through features, emissions, fixed-lag Viterbi and step events, tracker dropouts included.
#include "algorithms/recognition/recogniser_training.hpp"
#include "algorithms/recognition/workflow_decoding.hpp"
#include "simulator/motion/trajectory_dataset_writer.hpp"
#include "simulator/workbench_layout.hpp"
#include "tests/recognition/recognition_test_models.hpp"
#include "tests/support/counting_new.hpp"

#include <gtest/gtest.h>

namespace handgrid::recognition {
namespace {

constexpr std::uint64_t kSeed = 11;

std::vector<ZoneBox> layout_zones() {
  const sim::WorkbenchLayout layout;
  return {{"cube_vendor", layout.cube_vendor_zone.min_m, layout.cube_vendor_zone.max_m},
          {"bolt_box", layout.bolt_box_zone.min_m, layout.bolt_box_zone.max_m},
          {"tower", layout.tower_zone.min_m, layout.tower_zone.max_m}};
}

LabelledSequence to_labelled(const formats::TrajectorySequence& s) {
  LabelledSequence out;
  for (const auto& x : s.samples) {
    out.left_m.emplace_back(x.left_m);
    out.right_m.emplace_back(x.right_m);
    out.left_labels.push_back(x.left_action);
    out.right_labels.push_back(x.right_action);
  }
  return out;
}

void expect_no_allocation_after_warm_up(
    Arithmetic arithmetic, HmmTrainingOptions training,
    const FeatureDefinition& features = default_feature_definition()) {
  std::vector<LabelledSequence> train;
  for (int subject = 1; subject <= 3; ++subject) {
    for (const auto& s : sim::subject_trajectories(subject, 2, kSeed)) {
      train.push_back(to_labelled(s));
    }
  }
  const RecognitionModel model = train_recognition_model(test_models::tower_grammar(), features,
                                                         layout_zones(), train, training);
  const LabelledSequence test = to_labelled(sim::subject_trajectories(4, 1, kSeed).front());
  ASSERT_GT(test.left_m.size(), 2000u);

  OnlineDecoderOptions options;
  options.arithmetic = arithmetic;
  OnlineWorkflowDecoder decoder(model, layout_zones(), options);
  // The daemon keeps one output and clears it every frame; reserved once, as it would be.
  OnlineWorkflowOutput out;
  for (OnlineDecoding* d : {&out.left, &out.right}) {
    d->frames.reserve(4);
    d->steps.reserve(4);
  }
  const std::size_t warm_up = 200;
  long steps = 0;
  long frames = 0;
  long before = 0;
  for (std::size_t t = 0; t < test.left_m.size(); ++t) {
    if (t == warm_up) before = handgrid::test::allocations_so_far();
    // Every 97th frame the tracker loses the left hand, so the gap bridge works too.
    const auto left = t % 97 == 0 ? std::optional<cv::Vec3d>() : test.left_m[t];
    out.left.frames.clear();
    out.left.steps.clear();
    out.right.frames.clear();
    out.right.steps.clear();
    decoder.push(left, test.right_m[t], out);
    frames += static_cast<long>(out.left.frames.size());
    steps += static_cast<long>(out.left.steps.size() + out.right.steps.size());
  }
  const long during = handgrid::test::allocations_so_far() - before;
  ASSERT_GT(before, 0) << "the counting operator new is not in use";
  EXPECT_EQ(frames, static_cast<long>(test.left_m.size()) - decoder.latency_frames());
  EXPECT_GT(steps, 10) << "the sequence should have run through many actions";
  EXPECT_EQ(during, 0);
}

TEST(DecoderAllocation, FixedPointOnlineDecoderAllocatesNothingPerFrame) {
  HmmTrainingOptions training;
  training.context_min_segments = 2;
  expect_no_allocation_after_warm_up(Arithmetic::fixed_point, training);
}

TEST(DecoderAllocation, FixedPointOnlineDecoderWithDurationFloorAllocatesNothingPerFrame) {
  HmmTrainingOptions training;
  training.duration_floor = 0.8;
  expect_no_allocation_after_warm_up(Arithmetic::fixed_point, training);
}

TEST(DecoderAllocation, FixedPointOnlineDecoderWithZoneDwellAllocatesNothingPerFrame) {
  FeatureDefinition features = default_feature_definition();
  features.zone_dwell = true;
  features.zone_dwell_cap_s = 10.0;
  expect_no_allocation_after_warm_up(Arithmetic::fixed_point, {}, features);
}

TEST(DecoderAllocation, FixedPointOnlineDecoderWithZoneRiseAllocatesNothingPerFrame) {
  FeatureDefinition features = default_feature_definition();
  features.zone_dwell = true;
  features.zone_dwell_start_at_cap = true;
  features.zone_rise = true;
  expect_no_allocation_after_warm_up(Arithmetic::fixed_point, {}, features);
}

TEST(DecoderAllocation, FloatOnlineDecoderAllocatesNothingPerFrame) {
  HmmTrainingOptions training;
  training.context_min_segments = 2;
  expect_no_allocation_after_warm_up(Arithmetic::float64, training);
}

}  // namespace
}  // namespace handgrid::recognition
