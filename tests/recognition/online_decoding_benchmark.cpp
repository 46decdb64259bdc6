// Cost of the online decoder per frame for both hands (features, emissions, fixed-lag Viterbi
// with its confidence), fixed point as the board runs it and float for comparison; and of the
// offline Viterbi over a whole sequence.
#include "algorithms/recognition/recogniser_training.hpp"
#include "algorithms/recognition/workflow_decoding.hpp"
#include "simulator/motion/trajectory_dataset_writer.hpp"
#include "simulator/workbench_layout.hpp"
#include "tests/recognition/recognition_test_models.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace handgrid;
using namespace handgrid::recognition;

struct Fixture {
  std::vector<ZoneBox> zones;
  RecognitionModel model;
  RecognitionModel floor_model;  // trained with a duration floor
  LabelledSequence sequence;
};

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

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    const sim::WorkbenchLayout layout;
    x.zones = {{"cube_vendor", layout.cube_vendor_zone.min_m, layout.cube_vendor_zone.max_m},
               {"bolt_box", layout.bolt_box_zone.min_m, layout.bolt_box_zone.max_m},
               {"tower", layout.tower_zone.min_m, layout.tower_zone.max_m}};
    std::vector<LabelledSequence> train;
    for (int subject = 1; subject <= 3; ++subject) {
      for (const auto& s : sim::subject_trajectories(subject, 2, 5))
        train.push_back(to_labelled(s));
    }
    x.model = train_recognition_model(test_models::tower_grammar(), default_feature_definition(),
                                      x.zones, train, {});
    HmmTrainingOptions with_floor;
    with_floor.duration_floor = 0.8;
    with_floor.max_states = 36;
    x.floor_model = train_recognition_model(
        test_models::tower_grammar(), default_feature_definition(), x.zones, train, with_floor);
    x.sequence = to_labelled(sim::subject_trajectories(4, 1, 5).front());
    return x;
  }();
  return f;
}

void online_per_frame(benchmark::State& state, Arithmetic arithmetic, bool duration_floor = false) {
  const Fixture& f = fixture();
  OnlineDecoderOptions options;
  options.arithmetic = arithmetic;
  OnlineWorkflowDecoder decoder(duration_floor ? f.floor_model : f.model, f.zones, options);
  OnlineWorkflowOutput out;
  const std::size_t n = f.sequence.left_m.size();
  std::size_t t = 0;
  for (auto _ : state) {
    decoder.push(f.sequence.left_m[t], f.sequence.right_m[t], out);
    if (++t == n) t = 0;
    if (out.left.frames.size() > 4096) {
      out.left.frames.clear();
      out.right.frames.clear();
      out.left.steps.clear();
      out.right.steps.clear();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_OnlineFrameBothHandsFixedPoint(benchmark::State& state) {
  online_per_frame(state, Arithmetic::fixed_point);
}
BENCHMARK(BM_OnlineFrameBothHandsFixedPoint);

// The model of --duration-floor 0.8 --max-states 36: several times the states.
void BM_OnlineFrameBothHandsFixedPointDurationFloor(benchmark::State& state) {
  online_per_frame(state, Arithmetic::fixed_point, true);
}
BENCHMARK(BM_OnlineFrameBothHandsFixedPointDurationFloor);

void BM_OnlineFrameBothHandsFloat(benchmark::State& state) {
  online_per_frame(state, Arithmetic::float64);
}
BENCHMARK(BM_OnlineFrameBothHandsFloat);

void BM_OfflineSequenceBothHands(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        decode_sequence(f.model, f.zones, f.sequence.left_m, f.sequence.right_m));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(f.sequence.left_m.size()));
}
BENCHMARK(BM_OfflineSequenceBothHands)->Unit(benchmark::kMillisecond);

}  // namespace
