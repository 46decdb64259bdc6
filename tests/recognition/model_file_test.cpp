// Model and grammar files: a hand-written file read back field by field, a written model read
// back unchanged, and the errors a broken file gets.
#include "formats/model_file.hpp"
#include "formats/format_error.hpp"
#include "formats/grammar_file.hpp"
#include "tests/recognition/recognition_test_models.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

using namespace handgrid;
using namespace handgrid::recognition;

std::filesystem::path write_text(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path;
}

// One state per action, two zone names per hand.
std::string small_model_text(const std::string& left_transitions,
                             const std::string& left_variants = "") {
  std::string dims = "[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]";
  std::string ones = "[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]";
  std::string state =
      "{stay: 0.75, next: 0.25, skip: 0, mean: " + dims + ", variance: " + ones + "}";
  auto actions = [&](const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += "      - {action: " + n + ", states: [" + state + "]}\n";
    return s;
  };
  return "format: handgrid-model/1\n"
         "grammar:\n"
         "  left: {actions: [idle, assemble], ordered: []}\n"
         "  right: {actions: [idle, reach_cube, grasp_cube, retract_cube],\n"
         "          ordered: [[reach_cube, grasp_cube, retract_cube]]}\n"
         "features: {fps: 60, smoothing_half_width: 2, max_bridged_gap: 2,\n"
         "           left_zones: [bolt_box, tower], right_zones: [cube_vendor, tower]}\n"
         "normalisation: {mean: " +
         dims + ", scale: " + ones +
         "}\n"
         "hands:\n"
         "  left:\n"
         "    initial: {idle: 1}\n"
         "    transitions: " +
         left_transitions +
         "\n"
         "    actions:\n" +
         actions({"idle", "assemble"}) + left_variants +
         "  right:\n"
         "    initial: {idle: 0.5, reach_cube: 0.5}\n"
         "    transitions: {idle: {reach_cube: 1}, reach_cube: {grasp_cube: 1},\n"
         "                  grasp_cube: {retract_cube: 1}, retract_cube: {idle: 1}}\n"
         "    actions:\n" +
         actions({"idle", "reach_cube", "grasp_cube", "retract_cube"});
}

TEST(ModelFile, ReadsAHandWrittenModel) {
  const auto file = write_text("small.model.yaml",
                               small_model_text("{idle: {assemble: 1}, assemble: {idle: 1}}"));
  const RecognitionModel m = formats::read_model(file);
  EXPECT_EQ(m.features.dimension(), 22);
  EXPECT_EQ(m.features.right_zones, (std::vector<std::string>{"cube_vendor", "tower"}));
  ASSERT_EQ(m.right.actions.size(), 4u);
  EXPECT_EQ(m.right.actions[2].action, Action::grasp_cube);
  EXPECT_DOUBLE_EQ(m.right.actions[2].hmm.states[0].stay, 0.75);
  EXPECT_DOUBLE_EQ(m.right.action_transition(2, 3), 1.0);
  EXPECT_DOUBLE_EQ(m.right.action_transition(2, 0), 0.0);
  EXPECT_DOUBLE_EQ(m.right.initial[1], 0.5);
  EXPECT_TRUE(m.grammar.right.allows(Action::grasp_cube, Action::retract_cube));
  EXPECT_FALSE(m.grammar.right.allows(Action::idle, Action::grasp_cube));
}

TEST(ModelFile, RejectsATransitionTheGrammarForbids) {
  const auto file = write_text("bad.model.yaml", small_model_text("{idle: {idle: 1}}"));
  try {
    formats::read_model(file);
    FAIL() << "expected a FormatError";
  } catch (const formats::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("does not allow idle -> idle"), std::string::npos)
        << e.what();
    EXPECT_GT(e.line(), 0);
  }
}

TEST(ModelFile, WrittenModelReadsBackUnchanged) {
  const auto in = formats::read_model(write_text(
      "round.model.yaml", small_model_text("{idle: {assemble: 1}, assemble: {idle: 1}}")));
  const auto path = std::filesystem::path(::testing::TempDir()) / "round-trip.model.yaml";
  formats::write_model(path, in);
  const auto out = formats::read_model(path);
  EXPECT_EQ(out.features.left_zones, in.features.left_zones);
  EXPECT_EQ(out.right.actions.size(), in.right.actions.size());
  EXPECT_DOUBLE_EQ(out.right.actions[3].hmm.states[0].next, 0.25);
  EXPECT_DOUBLE_EQ(out.left.action_transition(1, 0), 1.0);
}

TEST(ModelFile, OlderModelsHaveNoEarlyExits) {
  const RecognitionModel m = formats::read_model(write_text(
      "no-leave.model.yaml", small_model_text("{idle: {assemble: 1}, assemble: {idle: 1}}")));
  for (const CompositeHmm* hand : {&m.left, &m.right}) {
    for (const auto& a : hand->actions) EXPECT_DOUBLE_EQ(a.hmm.states[0].leave, 0.0);
  }
}

std::string early_exit_model_text(const std::string& leave) {
  std::string text = small_model_text("{idle: {assemble: 1}, assemble: {idle: 1}}");
  // The left hand's idle, its first state: stay 0.75 and next 0.25 become 0.5 and 0.25.
  const std::string moves = "{stay: 0.75, next: 0.25, skip: 0,";
  text.replace(text.find(moves, text.find("hands:")), moves.size(),
               "{stay: 0.5, next: 0.25, skip: 0, leave: " + leave + ",");
  return text;
}

TEST(ModelFile, EarlyExitReadsBackAndMustSumToOne) {
  const RecognitionModel in =
      formats::read_model(write_text("leave.model.yaml", early_exit_model_text("0.25")));
  EXPECT_DOUBLE_EQ(in.left.actions[0].hmm.states[0].leave, 0.25);
  EXPECT_DOUBLE_EQ(in.left.actions[1].hmm.states[0].leave, 0.0);
  const auto path = std::filesystem::path(::testing::TempDir()) / "leave-round-trip.model.yaml";
  formats::write_model(path, in);
  const RecognitionModel out = formats::read_model(path);
  EXPECT_DOUBLE_EQ(out.left.actions[0].hmm.states[0].leave, 0.25);
  EXPECT_DOUBLE_EQ(out.left.actions[0].hmm.states[0].stay, 0.5);
  EXPECT_DOUBLE_EQ(out.left.actions[1].hmm.states[0].leave, 0.0);
  try {
    formats::read_model(write_text("leave-bad.model.yaml", early_exit_model_text("0.3")));
    FAIL() << "expected a FormatError";
  } catch (const formats::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("stay + next + skip + leave is not 1"), std::string::npos)
        << e.what();
  }
}

// The left hand's idle, its first state, as a mixture of two components: one at the state's
// zero mean, one at 2 in every dimension with variance 0.5.
std::string mixture_model_text(const std::string& first_weight, const std::string& second_weight) {
  std::string text = small_model_text("{idle: {assemble: 1}, assemble: {idle: 1}}");
  const std::string ones = "[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]";
  const std::string halves =
      "[.5, .5, .5, .5, .5, .5, .5, .5, .5, .5, .5, .5, .5, .5, .5, .5, "
      ".5, .5, .5, .5, .5, .5]";
  const std::string twos = "[2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2]";
  const std::string zeros = "[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]";
  const std::string end = "variance: " + ones + "}";
  text.replace(text.find(end, text.find("hands:")), end.size(),
               "variance: " + ones + ", mixture: [{weight: " + first_weight + ", mean: " + zeros +
                   ", variance: " + ones + "}, {weight: " + second_weight + ", mean: " + twos +
                   ", variance: " + halves + "}]}");
  return text;
}

TEST(ModelFile, OlderModelsHaveOneGaussianPerState) {
  const RecognitionModel m = formats::read_model(write_text(
      "no-mixture.model.yaml", small_model_text("{idle: {assemble: 1}, assemble: {idle: 1}}")));
  for (const CompositeHmm* hand : {&m.left, &m.right}) {
    for (const auto& a : hand->actions) EXPECT_TRUE(a.hmm.states[0].mixture.empty());
  }
  const auto path = std::filesystem::path(::testing::TempDir()) / "no-mixture-out.model.yaml";
  formats::write_model(path, m);
  std::ifstream written(path);
  const std::string text((std::istreambuf_iterator<char>(written)),
                         std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("mixture"), std::string::npos);
}

TEST(ModelFile, MixtureReadsBackAndItsWeightsMustSumToOne) {
  const RecognitionModel in =
      formats::read_model(write_text("mixture.model.yaml", mixture_model_text("0.25", "0.75")));
  const GaussianState& state = in.left.actions[0].hmm.states[0];
  ASSERT_EQ(state.components(), 2);
  EXPECT_DOUBLE_EQ(state.mixture[0].weight, 0.25);
  EXPECT_DOUBLE_EQ(state.mixture[1].mean[21], 2.0);
  EXPECT_DOUBLE_EQ(state.mixture[1].variance[0], 0.5);
  EXPECT_TRUE(in.left.actions[1].hmm.states[0].mixture.empty());
  const auto path = std::filesystem::path(::testing::TempDir()) / "mixture-round-trip.model.yaml";
  formats::write_model(path, in);
  const RecognitionModel out = formats::read_model(path);
  const GaussianState& back = out.left.actions[0].hmm.states[0];
  ASSERT_EQ(back.components(), 2);
  for (int c = 0; c < 2; ++c) {
    EXPECT_DOUBLE_EQ(back.mixture[c].weight, state.mixture[c].weight);
    EXPECT_EQ(back.mixture[c].mean, state.mixture[c].mean);
    EXPECT_EQ(back.mixture[c].variance, state.mixture[c].variance);
  }
  EXPECT_EQ(back.mean, state.mean);
  EXPECT_TRUE(out.left.actions[1].hmm.states[0].mixture.empty());
  try {
    formats::read_model(write_text("mixture-bad.model.yaml", mixture_model_text("0.25", "0.7")));
    FAIL() << "expected a FormatError";
  } catch (const formats::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("the mixture weights do not sum to 1"), std::string::npos)
        << e.what();
  }
}

// Each hand seeing only its own block: 9 kinematic dimensions and two zones, 11 per state.
std::string own_hand_model_text(const std::string& state_dims) {
  std::string text = small_model_text("{idle: {assemble: 1}, assemble: {idle: 1}}");
  const std::string zones = "right_zones: [cube_vendor, tower]}";
  text.replace(text.find(zones), zones.size(),
               "right_zones: [cube_vendor, tower], other_hand: false}");
  const std::string wide =
      "mean: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]";
  const std::string narrow = "mean: " + state_dims;
  // The normalisation keeps the whole vector; only the states after hands: shrink.
  const auto hands = text.find("hands:");
  for (auto at = text.find(wide, hands); at != std::string::npos; at = text.find(wide, at)) {
    text.replace(at, wide.size(), narrow);
  }
  const std::string wide_ones =
      "variance: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]";
  for (auto at = text.find(wide_ones, hands); at != std::string::npos;
       at = text.find(wide_ones, at)) {
    text.replace(at, wide_ones.size(), "variance: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]");
  }
  return text;
}

TEST(ModelFile, OlderModelsWithoutOtherHandSeeTheWholeVector) {
  const RecognitionModel m = formats::read_model(write_text(
      "legacy.model.yaml", small_model_text("{idle: {assemble: 1}, assemble: {idle: 1}}")));
  EXPECT_TRUE(m.features.other_hand);
  EXPECT_EQ(m.features.observed_dimension(HandSide::right), 22);
  EXPECT_EQ(m.features.observed_offset(HandSide::right), 0);
}

TEST(ModelFile, OwnHandModelHasStatesOfItsHandsBlockAndReadsBack) {
  const RecognitionModel in = formats::read_model(
      write_text("own.model.yaml", own_hand_model_text("[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]")));
  EXPECT_FALSE(in.features.other_hand);
  EXPECT_EQ(in.left.dimension(), 11);
  EXPECT_EQ(in.right.dimension(), 11);
  // The right block starts after the left one: 9 kinematic + 2 zone dimensions.
  EXPECT_EQ(in.features.observed_offset(HandSide::right), 11);
  const auto path = std::filesystem::path(::testing::TempDir()) / "own-round-trip.model.yaml";
  formats::write_model(path, in);
  const RecognitionModel out = formats::read_model(path);
  EXPECT_FALSE(out.features.other_hand);
  EXPECT_EQ(out.right.dimension(), 11);
}

TEST(ModelFile, OwnHandModelRejectsAStateOfTheWholeVector) {
  const std::string text = own_hand_model_text("[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]");
  std::string wrong = text;
  const std::string first = "mean: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]";
  wrong.replace(wrong.find(first), first.size(),
                "mean: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]");
  EXPECT_THROW(formats::read_model(write_text("own-wrong.model.yaml", wrong)),
               formats::FormatError);
}

TEST(ModelFile, OlderModelsHaveNoRiseAndCountDwellFromZero) {
  const RecognitionModel m = formats::read_model(write_text(
      "legacy-rise.model.yaml", small_model_text("{idle: {assemble: 1}, assemble: {idle: 1}}")));
  EXPECT_FALSE(m.features.zone_rise);
  EXPECT_FALSE(m.features.zone_dwell_start_at_cap);
}

TEST(ModelFile, RiseAndDwellStartReadBack) {
  RecognitionModel in = formats::read_model(write_text(
      "rise.model.yaml", small_model_text("{idle: {assemble: 1}, assemble: {idle: 1}}")));
  in.features.zone_dwell = true;
  in.features.zone_dwell_start_at_cap = true;
  in.features.zone_rise = true;
  in.features.zone_rise_smoothing_s = 0.125;
  // Two zones per hand: 9 + 2 · 3 = 15 per hand, 30 in all; the states see the whole vector.
  ASSERT_EQ(in.features.dimension(), 30);
  in.normalisation.mean = Eigen::VectorXd::Zero(30);
  in.normalisation.scale = Eigen::VectorXd::Ones(30);
  for (CompositeHmm* hand : {&in.left, &in.right}) {
    for (ActionHmm& a : hand->actions) {
      for (GaussianState& s : a.hmm.states) {
        s.mean = Eigen::VectorXd::Zero(30);
        s.variance = Eigen::VectorXd::Ones(30);
      }
    }
  }
  const auto path = std::filesystem::path(::testing::TempDir()) / "rise-round-trip.model.yaml";
  formats::write_model(path, in);
  const RecognitionModel out = formats::read_model(path);
  EXPECT_TRUE(out.features.zone_rise);
  EXPECT_TRUE(out.features.zone_dwell_start_at_cap);
  EXPECT_DOUBLE_EQ(out.features.zone_rise_smoothing_s, 0.125);
  EXPECT_EQ(out.features.dimension(), 30);
  EXPECT_EQ(out.features.dimension_names()[29], "right_rise_in_tower");
  EXPECT_EQ(out.right.dimension(), 30);
}

TEST(ModelFile, OlderModelsHaveNoStillness) {
  const RecognitionModel m = formats::read_model(write_text(
      "legacy-still.model.yaml", small_model_text("{idle: {assemble: 1}, assemble: {idle: 1}}")));
  EXPECT_FALSE(m.features.stillness);
  EXPECT_DOUBLE_EQ(m.features.zone_soft_edge_m, 0.0);
}

TEST(ModelFile, StillnessReadsBack) {
  RecognitionModel in = formats::read_model(write_text(
      "still.model.yaml", small_model_text("{idle: {assemble: 1}, assemble: {idle: 1}}")));
  in.features.stillness = true;
  in.features.stillness_radius_m = 0.025;
  in.features.stillness_cap_s = 4.5;
  in.features.stillness_smoothing_s = 0.0625;
  in.features.zone_soft_edge_m = 0.015;
  const int d = in.features.dimension();
  in.normalisation.mean = Eigen::VectorXd::Zero(d);
  in.normalisation.scale = Eigen::VectorXd::Ones(d);
  for (CompositeHmm* hand : {&in.left, &in.right}) {
    for (ActionHmm& a : hand->actions) {
      for (GaussianState& s : a.hmm.states) {
        s.mean = Eigen::VectorXd::Zero(d);
        s.variance = Eigen::VectorXd::Ones(d);
      }
    }
  }
  const auto path = std::filesystem::path(::testing::TempDir()) / "still-round-trip.model.yaml";
  formats::write_model(path, in);
  const RecognitionModel out = formats::read_model(path);
  EXPECT_TRUE(out.features.stillness);
  EXPECT_DOUBLE_EQ(out.features.stillness_radius_m, 0.025);
  EXPECT_DOUBLE_EQ(out.features.stillness_cap_s, 4.5);
  EXPECT_DOUBLE_EQ(out.features.stillness_smoothing_s, 0.0625);
  EXPECT_DOUBLE_EQ(out.features.zone_soft_edge_m, 0.015);
  EXPECT_EQ(out.features.dimension(), d);
  EXPECT_EQ(out.features.dimension_names().back(), "right_seconds_still");
  EXPECT_EQ(out.right.dimension(), d);
}

// The left hand's assemble with a variant entered only after idle (composite_hmm.hpp).
std::string model_with_variant_text(const std::string& left_transitions) {
  const std::string dims = "[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]";
  const std::string ones = "[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]";
  return small_model_text(left_transitions,
                          "      - {action: assemble, after: idle, states: [{stay: 0.5, next: "
                          "0.5, skip: 0, mean: " +
                              dims + ", variance: " + ones + "}]}\n");
}

TEST(ModelFile, VariantAfterAnActionReadsBackAndTakesOverItsEntry) {
  const auto in = formats::read_model(write_text(
      "variant.model.yaml", model_with_variant_text("{idle: {assemble after idle: 1}, assemble: "
                                                    "{idle: 1}, assemble after idle: {idle: 1}}")));
  ASSERT_EQ(in.left.actions.size(), 3u);
  EXPECT_EQ(in.left.actions[2].action, Action::assemble);
  EXPECT_EQ(in.left.actions[2].after, Action::idle);
  EXPECT_DOUBLE_EQ(in.left.actions[2].hmm.states[0].stay, 0.5);
  EXPECT_DOUBLE_EQ(in.left.action_transition(0, 2), 1.0);
  const auto path = std::filesystem::path(::testing::TempDir()) / "variant-round.model.yaml";
  formats::write_model(path, in);
  const auto out = formats::read_model(path);
  ASSERT_EQ(out.left.actions.size(), 3u);
  EXPECT_EQ(out.left.actions[2].after, Action::idle);
  EXPECT_DOUBLE_EQ(out.left.action_transition(2, 0), 1.0);
  EXPECT_DOUBLE_EQ(out.left.action_transition(0, 2), 1.0);
}

TEST(ModelFile, GeneralModelIsNotEnteredWhereItsVariantIs) {
  // idle -> assemble must go to "assemble after idle" once that variant exists.
  try {
    formats::read_model(
        write_text("variant-bad.model.yaml",
                   model_with_variant_text("{idle: {assemble: 1}, assemble: {idle: 1}}")));
    FAIL() << "expected a FormatError";
  } catch (const formats::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("idle -> assemble"), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0);
  }
}

TEST(GrammarFile, TheShippedGrammarIsThePapers) {
  const Grammar g = formats::read_grammar(std::filesystem::path(HANDGRID_SOURCE_DIR) /
                                          "models/tower-task.grammar.yaml");
  const Grammar expected = test_models::tower_grammar();
  EXPECT_EQ(g.right.actions, expected.right.actions);
  EXPECT_EQ(g.left.actions, expected.left.actions);
  EXPECT_EQ(g.right.ordered_chains, expected.right.ordered_chains);
  EXPECT_EQ(g.left.ordered_chains, expected.left.ordered_chains);
}

TEST(GrammarFile, UnknownActionIsNamedWithItsLine) {
  const auto file = write_text("bad.grammar.yaml",
                               "format: handgrid-grammar/1\nhands:\n"
                               "  left: {actions: [idle, juggle]}\n"
                               "  right: {actions: [idle]}\n");
  try {
    formats::read_grammar(file);
    FAIL() << "expected a FormatError";
  } catch (const formats::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("juggle"), std::string::npos);
    EXPECT_EQ(e.line(), 3);
  }
}

}  // namespace
