// The recogniser end to end on a few simulated subjects: trained on two, decoding a third.
// Checks that the fixed-point run-time decoder agrees with the float reference, that the online
// decoder keeps its latency bound and its step events tile the sequence, and that recognition
// is far above chance on a subject not trained on.
#include "algorithms/recognition/assembly_log.hpp"
#include "algorithms/recognition/recogniser_training.hpp"
#include "algorithms/recognition/recognition_scores.hpp"
#include "algorithms/recognition/workflow_decoding.hpp"
#include "simulator/motion/trajectory_dataset_writer.hpp"
#include "simulator/workbench_layout.hpp"
#include "tests/recognition/recognition_test_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using namespace handgrid;
using namespace handgrid::recognition;

constexpr std::uint64_t kSeed = 11;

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

std::vector<ZoneBox> layout_zones() {
  const sim::WorkbenchLayout layout;
  return {{"cube_vendor", layout.cube_vendor_zone.min_m, layout.cube_vendor_zone.max_m},
          {"bolt_box", layout.bolt_box_zone.min_m, layout.bolt_box_zone.max_m},
          {"tower", layout.tower_zone.min_m, layout.tower_zone.max_m}};
}

class SimulatedDecoding : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::vector<LabelledSequence> train;
    for (int subject = 1; subject <= 3; ++subject) {
      for (const auto& s : sim::subject_trajectories(subject, 2, kSeed)) {
        train.push_back(to_labelled(s));
      }
    }
    model_ = new RecognitionModel(train_recognition_model(
        test_models::tower_grammar(), default_feature_definition(), layout_zones(), train, {}));
    HmmTrainingOptions with_variants;
    with_variants.context_min_segments = 2;
    variant_model_ = new RecognitionModel(
        train_recognition_model(test_models::tower_grammar(), default_feature_definition(),
                                layout_zones(), train, with_variants));
    HmmTrainingOptions with_floor;
    with_floor.duration_floor = 0.8;
    floor_model_ = new RecognitionModel(train_recognition_model(test_models::tower_grammar(),
                                                                default_feature_definition(),
                                                                layout_zones(), train, with_floor));
    HmmTrainingOptions with_exits;
    with_exits.early_exit_actions = {Action::idle};
    exit_model_ = new RecognitionModel(train_recognition_model(test_models::tower_grammar(),
                                                               default_feature_definition(),
                                                               layout_zones(), train, with_exits));
    // The train command's defaults: own hand's block plus the zone dwell and rise features and
    // the graded zone activations.
    FeatureDefinition with_dwell = default_feature_definition();
    with_dwell.zone_dwell = true;
    with_dwell.zone_dwell_cap_s = 10.0;
    with_dwell.zone_dwell_start_at_cap = true;
    with_dwell.zone_rise = true;
    with_dwell.zone_soft_edge_m = 0.06;
    dwell_model_ = new RecognitionModel(train_recognition_model(
        test_models::tower_grammar(), with_dwell, layout_zones(), train, {}));
    FeatureDefinition with_stillness = with_dwell;
    with_stillness.stillness = true;
    stillness_model_ = new RecognitionModel(train_recognition_model(
        test_models::tower_grammar(), with_stillness, layout_zones(), train, {}));
    HmmTrainingOptions with_mixtures;
    with_mixtures.mixtures = 3;
    with_mixtures.mixture_actions = {Action::idle, Action::assemble};
    mixture_model_ = new RecognitionModel(
        train_recognition_model(test_models::tower_grammar(), default_feature_definition(),
                                layout_zones(), train, with_mixtures));
    FeatureDefinition both_hands = default_feature_definition();
    both_hands.other_hand = true;
    both_hands_model_ = new RecognitionModel(train_recognition_model(
        test_models::tower_grammar(), both_hands, layout_zones(), train, {}));
    test_ = new std::vector<LabelledSequence>();
    for (const auto& s : sim::subject_trajectories(4, 2, kSeed)) test_->push_back(to_labelled(s));
  }
  static void TearDownTestSuite() {
    delete model_;
    delete variant_model_;
    delete floor_model_;
    delete exit_model_;
    delete dwell_model_;
    delete stillness_model_;
    delete both_hands_model_;
    delete mixture_model_;
    delete test_;
  }

  static OnlineWorkflowOutput run_online(const LabelledSequence& s, Arithmetic arithmetic,
                                         const RecognitionModel* model = model_) {
    OnlineDecoderOptions options;
    options.arithmetic = arithmetic;
    OnlineWorkflowDecoder decoder(*model, layout_zones(), options);
    OnlineWorkflowOutput out;
    for (std::size_t t = 0; t < s.left_m.size(); ++t) decoder.push(s.left_m[t], s.right_m[t], out);
    decoder.finish(out);
    return out;
  }

  static double online_agreement(const RecognitionModel* model) {
    long long frames = 0, agree = 0;
    for (const auto& s : *test_) {
      const auto fixed = run_online(s, Arithmetic::fixed_point, model);
      const auto reference = run_online(s, Arithmetic::float64, model);
      for (const HandSide hand : kBothHands) {
        const auto& a = hand == HandSide::left ? fixed.left : fixed.right;
        const auto& b = hand == HandSide::left ? reference.left : reference.right;
        EXPECT_EQ(a.frames.size(), s.left_m.size());
        EXPECT_EQ(b.frames.size(), s.left_m.size());
        for (std::size_t t = 0; t < std::min(a.frames.size(), b.frames.size()); ++t) {
          ++frames;
          agree += a.frames[t].action == b.frames[t].action;
        }
      }
    }
    return static_cast<double>(agree) / static_cast<double>(frames);
  }

  static RecognitionModel* model_;
  static RecognitionModel* variant_model_;
  static RecognitionModel* floor_model_;
  static RecognitionModel* exit_model_;
  static RecognitionModel* dwell_model_;
  static RecognitionModel* stillness_model_;
  static RecognitionModel* both_hands_model_;
  static RecognitionModel* mixture_model_;
  static std::vector<LabelledSequence>* test_;
};

RecognitionModel* SimulatedDecoding::model_ = nullptr;
RecognitionModel* SimulatedDecoding::variant_model_ = nullptr;
RecognitionModel* SimulatedDecoding::floor_model_ = nullptr;
RecognitionModel* SimulatedDecoding::exit_model_ = nullptr;
RecognitionModel* SimulatedDecoding::dwell_model_ = nullptr;
RecognitionModel* SimulatedDecoding::stillness_model_ = nullptr;
RecognitionModel* SimulatedDecoding::both_hands_model_ = nullptr;
RecognitionModel* SimulatedDecoding::mixture_model_ = nullptr;
std::vector<LabelledSequence>* SimulatedDecoding::test_ = nullptr;

TEST_F(SimulatedDecoding, FixedPointOnlineAgreesWithFloatOnline) {
  EXPECT_GE(online_agreement(model_), 0.999);
}

TEST_F(SimulatedDecoding, FixedPointOnlineAgreesWithFloatOnlineWithActionVariants) {
  ASSERT_GT(variant_model_->right.actions.size(), model_->right.actions.size());
  EXPECT_GE(online_agreement(variant_model_), 0.999);
}

TEST_F(SimulatedDecoding, FixedPointOnlineAgreesWithFloatOnlineWithDurationFloor) {
  ASSERT_GT(floor_model_->right.state_count(), model_->right.state_count());
  EXPECT_GE(online_agreement(floor_model_), 0.999);
}

TEST_F(SimulatedDecoding, FixedPointOnlineAgreesWithFloatOnlineWithEarlyExits) {
  double leave = 0.0;
  for (const auto& s : exit_model_->right.actions.front().hmm.states) leave += s.leave;
  ASSERT_GT(leave, 0.0);  // idle, the first action, may leave early
  EXPECT_GE(online_agreement(exit_model_), 0.999);
}

TEST_F(SimulatedDecoding, FixedPointOnlineAgreesWithFloatOnlineWithZoneDwell) {
  ASSERT_EQ(dwell_model_->right.dimension(), 9 + 3 + 3 + 3);  // activations, dwell, rise
  EXPECT_GE(online_agreement(dwell_model_), 0.999);
}

TEST_F(SimulatedDecoding, FixedPointOnlineAgreesWithFloatOnlineWithStillness) {
  ASSERT_EQ(stillness_model_->right.dimension(), 9 + 3 + 3 + 3 + 1);  // and the clock
  EXPECT_GE(online_agreement(stillness_model_), 0.999);
}

TEST_F(SimulatedDecoding, FixedPointOnlineAgreesWithFloatOnlineSeeingTheOtherHand) {
  ASSERT_EQ(both_hands_model_->left.dimension(), (9 + 2) + (9 + 3));
  ASSERT_EQ(model_->left.dimension(), 9 + 2);
  EXPECT_GE(online_agreement(both_hands_model_), 0.999);
}

// Mixture states in idle and assemble only; the other actions keep one Gaussian per state.
bool has_mixtures(const CompositeHmm& hand, Action action) {
  for (const ActionHmm& a : hand.actions) {
    if (a.action != action) continue;
    for (const GaussianState& s : a.hmm.states) {
      if (!s.mixture.empty()) return true;
    }
  }
  return false;
}

TEST_F(SimulatedDecoding, FixedPointOnlineAgreesWithFloatOnlineWithMixtures) {
  ASSERT_TRUE(has_mixtures(mixture_model_->left, Action::idle));
  ASSERT_TRUE(has_mixtures(mixture_model_->right, Action::assemble));
  ASSERT_FALSE(has_mixtures(mixture_model_->right, Action::reach_cube));
  EXPECT_GE(online_agreement(mixture_model_), 0.999);
}

double offline_agreement(const RecognitionModel& model,
                         const std::vector<LabelledSequence>& sequences) {
  long long frames = 0, agree = 0;
  for (const auto& s : sequences) {
    const auto fixed =
        decode_sequence(model, layout_zones(), s.left_m, s.right_m, Arithmetic::fixed_point);
    const auto reference = decode_sequence(model, layout_zones(), s.left_m, s.right_m);
    for (std::size_t t = 0; t < s.left_m.size(); ++t) {
      frames += 2;
      agree += (fixed.left[t] == reference.left[t]) + (fixed.right[t] == reference.right[t]);
    }
  }
  return static_cast<double>(agree) / static_cast<double>(frames);
}

TEST_F(SimulatedDecoding, FixedPointOfflineAgreesWithFloatOffline) {
  EXPECT_GE(offline_agreement(*model_, *test_), 0.999);
}

TEST_F(SimulatedDecoding, FixedPointOfflineAgreesWithFloatOfflineWithMixtures) {
  EXPECT_GE(offline_agreement(*mixture_model_, *test_), 0.999);
}

TEST_F(SimulatedDecoding, OnlineLatencyIsWithinThreeTenthsOfASecond) {
  OnlineWorkflowDecoder decoder(*model_, layout_zones());
  EXPECT_LE(decoder.latency_frames(), 18);  // 0.3 s at 60 Hz
  OnlineWorkflowOutput out;
  const auto& s = test_->front();
  for (std::size_t t = 0; t < 100; ++t) {
    decoder.push(s.left_m[t], s.right_m[t], out);
    // Frame t - latency is final once frame t is in, and nothing later.
    const long long expected =
        std::max<long long>(0, static_cast<long long>(t) + 1 - decoder.latency_frames());
    ASSERT_EQ(static_cast<long long>(out.right.frames.size()), expected);
  }
}

TEST_F(SimulatedDecoding, StepEventsTileTheSequenceAndFeedTheLog) {
  const auto& s = test_->front();
  const auto out = run_online(s, Arithmetic::fixed_point);
  long long next = 0;
  for (const StepEvent& e : out.right.steps) {
    EXPECT_EQ(e.start_frame, next);
    EXPECT_GT(e.end_frame, e.start_frame);
    next = e.end_frame;
  }
  EXPECT_EQ(next, static_cast<long long>(s.right_m.size()));
  for (const DecodedFrame& f : out.right.frames) {
    EXPECT_GE(f.confidence, 0.5);
    EXPECT_LE(f.confidence, 1.0);
  }
  AssemblyLog log(60.0);
  for (const StepEvent& e : out.right.steps) log.add(HandSide::right, e);
  log.close();
  // A tower has six cubes, all taken by the right hand.
  EXPECT_GE(log.tower_level(), 4);
  EXPECT_LE(log.tower_level(), 8);
}

TEST_F(SimulatedDecoding, RecognisesAnUnseenSubjectFarAboveChance) {
  RecognitionScores left, right;
  for (const auto& s : *test_) {
    const auto d = decode_sequence(*model_, layout_zones(), s.left_m, s.right_m);
    left.add(s.left_labels, d.left);
    right.add(s.right_labels, d.right);
  }
  EXPECT_GT(right.general_movement_accuracy(), 0.8);
  EXPECT_GT(left.general_movement_accuracy(), 0.75);
}

}  // namespace
