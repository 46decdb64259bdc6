// Forward, Viterbi and Baum-Welch on models small enough to work out by hand.
#include "algorithms/recognition/baum_welch.hpp"
#include "algorithms/recognition/composite_forward.hpp"
#include "algorithms/recognition/emission_scores.hpp"
#include "algorithms/recognition/fixed_lag_decoder.hpp"
#include "algorithms/recognition/left_right_hmm.hpp"
#include "tests/recognition/recognition_test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace {

using namespace handgrid::recognition;
using handgrid::recognition::test_models::state_1d;
using handgrid::recognition::test_models::two_action_model;

// Standard normal density at z.
double phi(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi); }

Eigen::MatrixXd row(std::initializer_list<double> values) {
  Eigen::MatrixXd m(1, static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double v : values) m(0, i++) = v;
  return m;
}

// Two states, means 0 and 2, unit variance. State 0 stays 0.6, moves on 0.4; state 1 stays 0.7
// and leaves the model with 0.3.
LeftRightHmm two_state_hmm() {
  LeftRightHmm h;
  h.states = {state_1d(0.0, 1.0, 0.6, 0.4, 0.0), state_1d(2.0, 1.0, 0.7, 0.3, 0.0)};
  return h;
}

TEST(LeftRightHmm, ForwardOfTwoFramesIsTheOnlyPath) {
  // Entered at state 0, it must reach state 1 and leave: phi(0) * 0.4 * phi(0) * 0.3.
  const double expected = std::log(phi(0.0) * 0.4 * phi(0.0) * 0.3);
  EXPECT_NEAR(two_state_hmm().log_likelihood(row({0.0, 2.0})), expected, 1e-12);
}

TEST(LeftRightHmm, ForwardOfThreeFramesSumsBothPaths) {
  // Paths 0,0,1 and 0,1,1 for observations 0, 0, 2.
  const double p001 = phi(0.0) * 0.6 * phi(0.0) * 0.4 * phi(0.0) * 0.3;
  const double p011 = phi(0.0) * 0.4 * phi(-2.0) * 0.7 * phi(0.0) * 0.3;
  EXPECT_NEAR(two_state_hmm().log_likelihood(row({0.0, 0.0, 2.0})), std::log(p001 + p011), 1e-12);
}

TEST(LeftRightHmm, SkipLeavesFromTheSecondLastState) {
  // Three states; state 0 may skip straight to state 2. One frame in 0, one in 2, then leave.
  LeftRightHmm h;
  h.states = {state_1d(0.0, 1.0, 0.5, 0.3, 0.2), state_1d(1.0, 1.0, 0.5, 0.5, 0.0),
              state_1d(2.0, 1.0, 0.6, 0.4, 0.0)};
  const double expected = std::log(phi(0.0) * 0.2 * phi(0.0) * 0.4);
  EXPECT_NEAR(h.log_likelihood(row({0.0, 2.0})), expected, 1e-12);
  EXPECT_EQ(h.minimum_length(), 2);
}

// Four states, means 0, 10, 20, 30, unit variance; states 0 and 1 may leave early with 0.2.
LeftRightHmm early_exit_hmm() {
  LeftRightHmm h;
  h.states = {state_1d(0.0, 1.0, 0.4, 0.2, 0.2), state_1d(10.0, 1.0, 0.4, 0.2, 0.2),
              state_1d(20.0, 1.0, 0.5, 0.3, 0.2), state_1d(30.0, 1.0, 0.5, 0.5, 0.0)};
  h.states[0].leave = 0.2;
  h.states[1].leave = 0.2;
  return h;
}

TEST(LeftRightHmm, EarlyExitLeavesFromTheFirstState) {
  const LeftRightHmm h = early_exit_hmm();
  // One frame in state 0, then straight out: phi(0) * 0.2.
  EXPECT_NEAR(h.log_likelihood(row({0.0})), std::log(phi(0.0) * 0.2), 1e-12);
  EXPECT_EQ(h.minimum_length(), 1);
  EXPECT_NEAR(h.log_exit(1), std::log(0.2), 1e-12);
  // The second last state leaves by its skip (0.2) and its early exit (none here).
  EXPECT_NEAR(h.log_exit(2), std::log(0.2), 1e-12);
  LeftRightHmm chain = h;
  chain.states[0].leave = 0.0;
  chain.states[1].leave = 0.0;
  EXPECT_EQ(chain.log_exit(0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(chain.minimum_length(), 2);
}

TEST(LeftRightHmm, DiagonalGaussianDensity) {
  LeftRightHmm h;
  GaussianState s;
  s.mean = Eigen::Vector2d(1.0, -1.0);
  s.variance = Eigen::Vector2d(4.0, 0.25);
  s.stay = 1.0;
  h.states = {s};
  // x = (3, -0.5): z = (1, 1) with standard deviations 2 and 0.5.
  const double expected = std::log(phi(1.0) / 2.0 * phi(1.0) / 0.5);
  EXPECT_NEAR(h.log_emission(0, Eigen::Vector2d(3.0, -0.5)), expected, 1e-12);
}

TEST(CompositeForward, TwoFramesOfTwoActions) {
  const CompositeHmm m = two_action_model();
  const Trellis<double> t = make_trellis<double>(m);
  const FloatEmissionScores e(m);
  std::vector<std::vector<double>> scores(2);
  e.compute(Eigen::VectorXd::Constant(1, 0.0), scores[0]);
  e.compute(Eigen::VectorXd::Constant(1, 4.0), scores[1]);
  // Paths: idle,idle  idle,assemble  assemble,idle  assemble,assemble.
  const double a = phi(0.0), b = phi(4.0);  // density near and far from a mean
  const double expected =
      0.5 * a * 0.9 * b + 0.5 * a * 0.1 * a + 0.5 * b * 0.1 * b + 0.5 * b * 0.9 * a;
  EXPECT_NEAR(forward_log_likelihood(t, scores), std::log(expected), 1e-12);
}

TEST(Viterbi, FollowsTheObservationsAcrossActions) {
  const CompositeHmm m = two_action_model();
  const Trellis<double> t = make_trellis<double>(m);
  const FloatEmissionScores e(m);
  std::vector<std::vector<double>> scores;
  for (const double x : {0.1, -0.3, 3.8, 4.2, 4.1, 0.2}) {
    scores.emplace_back();
    e.compute(Eigen::VectorXd::Constant(1, x), scores.back());
  }
  EXPECT_EQ(viterbi_states(t, scores), (std::vector<int>{0, 0, 1, 1, 1, 0}));
}

TEST(Viterbi, IntegerScoresGiveTheSamePath) {
  const CompositeHmm m = two_action_model();
  const Trellis<std::int32_t> t = make_trellis<std::int32_t>(m);
  const FixedEmissionScores e(m);
  std::vector<std::vector<std::int32_t>> scores;
  for (const double x : {0.1, -0.3, 3.8, 4.2, 4.1, 0.2}) {
    scores.emplace_back();
    e.compute(Eigen::VectorXd::Constant(1, x), scores.back());
  }
  EXPECT_EQ(viterbi_states(t, scores), (std::vector<int>{0, 0, 1, 1, 1, 0}));
}

TEST(FixedEmissionScores, QuantisedScoreOfOneDimension) {
  // log N(1; 0, 1) = -0.5 log(2 pi) - 0.5 = -1.4189385 nat = -1452.99 units of 1/1024 nat.
  const FixedEmissionScores e(two_action_model());
  std::vector<std::int32_t> out;
  e.compute(Eigen::VectorXd::Constant(1, 1.0), out);
  EXPECT_NEAR(out[0], -1453, 1);
}

TEST(FixedLagDecoder, LagLongerThanTheSequenceIsOfflineViterbi) {
  const CompositeHmm m = two_action_model();
  const Trellis<double> t = make_trellis<double>(m);
  const FloatEmissionScores e(m);
  FixedLagDecoder<double> decoder(t, 100);
  std::vector<LagDecision> decisions;
  for (const double x : {0.1, -0.3, 3.8, 4.2, 4.1, 0.2}) {
    std::vector<double> s;
    e.compute(Eigen::VectorXd::Constant(1, x), s);
    EXPECT_FALSE(decoder.push(s).has_value());
  }
  decisions = decoder.finish();
  std::vector<int> actions;
  for (const auto& d : decisions) actions.push_back(d.action);
  EXPECT_EQ(actions, (std::vector<int>{0, 0, 1, 1, 1, 0}));
  EXPECT_EQ(decisions.front().frame, 0);
  EXPECT_EQ(decisions.back().frame, 5);
}

TEST(FixedLagDecoder, DecidesExactlyLagFramesLate) {
  const CompositeHmm m = two_action_model();
  const Trellis<double> t = make_trellis<double>(m);
  const FloatEmissionScores e(m);
  FixedLagDecoder<double> decoder(t, 2);
  std::vector<double> s;
  e.compute(Eigen::VectorXd::Constant(1, 0.0), s);
  EXPECT_FALSE(decoder.push(s).has_value());
  EXPECT_FALSE(decoder.push(s).has_value());
  const auto first = decoder.push(s);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->frame, 0);
  EXPECT_EQ(first->action, 0);
  // Every frame fits idle far better than assemble (4 standard deviations away).
  EXPECT_GT(first->margin_nats, 5.0);
  EXPECT_EQ(decoder.finish().size(), 2u);
}

// Segments of a known two-state model with means 0 and 3: the first third of each segment near
// 0, the rest near 3. Deterministic generator.
std::vector<Eigen::MatrixXd> two_level_segments() {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::vector<Eigen::MatrixXd> segments;
  for (int k = 0; k < 60; ++k) {
    const int frames = 24 + k % 12;
    Eigen::MatrixXd x(1, frames);
    for (int t = 0; t < frames; ++t) x(0, t) = (3 * t < frames ? 0.0 : 3.0) + noise(rng);
    segments.push_back(x);
  }
  return segments;
}

TEST(BaumWelch, LikelihoodNeverDecreases) {
  const auto segments = two_level_segments();
  HmmTrainingOptions options;
  options.states = 3;
  options.variance_floor = 1e-3;
  LeftRightHmm h = segmental_initialisation(segments, options);
  double previous = -1e300;
  for (int i = 0; i < 8; ++i) {
    const double ll = baum_welch_step(h, segments, options.variance_floor);
    EXPECT_GE(ll, previous - 1e-6);
    previous = ll;
  }
}

TEST(BaumWelch, RecoversTheLevelsAndTheSpread) {
  HmmTrainingOptions options;
  options.states = 2;
  options.variance_floor = 1e-3;
  HmmTrainingReport report;
  const LeftRightHmm h = train_left_right_hmm(two_level_segments(), options, &report);
  EXPECT_TRUE(report.converged);
  EXPECT_NEAR(h.states[0].mean[0], 0.0, 0.1);
  EXPECT_NEAR(h.states[1].mean[0], 3.0, 0.1);
  EXPECT_NEAR(h.states[0].variance[0], 0.25, 0.05);
  EXPECT_NEAR(h.states[1].variance[0], 0.25, 0.05);
  // Segments of about 30 frames spend about 10 in state 0: leave it with about 1/10.
  EXPECT_NEAR(h.states[0].next + h.states[0].skip, 0.1, 0.03);
  for (const auto& s : h.states) EXPECT_NEAR(s.stay + s.next + s.skip, 1.0, 1e-9);
}

TEST(BaumWelch, AFrameFarFromEveryStateStaysFinite) {
  // A frame 500 standard deviations out underflows the scaled pass; the log-space one takes over.
  auto segments = two_level_segments();
  segments[3](0, 5) = 250.0;
  HmmTrainingOptions options;
  options.states = 2;
  options.variance_floor = 1e-3;
  const LeftRightHmm h = train_left_right_hmm(segments, options);
  for (const auto& s : h.states) {
    EXPECT_TRUE(std::isfinite(s.stay));
    EXPECT_TRUE(s.mean.allFinite());
    EXPECT_TRUE(s.variance.allFinite());
  }
  // The outlier sits in the first third of its segment: the second state's level is untouched.
  EXPECT_NEAR(h.states[1].mean[0], 3.0, 0.1);
}

TEST(BaumWelch, VarianceFloorHolds) {
  std::vector<Eigen::MatrixXd> constant(5, Eigen::MatrixXd::Zero(1, 10));
  HmmTrainingOptions options;
  options.states = 2;
  options.variance_floor = 0.3;
  const LeftRightHmm h = train_left_right_hmm(constant, options);
  for (const auto& s : h.states) EXPECT_DOUBLE_EQ(s.variance[0], 0.3);
}

TEST(BaumWelch, SkipsSegmentsShorterThanTheShortestPath) {
  auto segments = two_level_segments();
  segments.push_back(Eigen::MatrixXd::Zero(1, 2));
  HmmTrainingOptions options;
  options.states = 6;  // shortest path 3 frames
  HmmTrainingReport report;
  train_left_right_hmm(segments, options, &report);
  EXPECT_EQ(report.segments_skipped, 1);
  EXPECT_EQ(report.segments_used, 60);
}

TEST(BaumWelch, EarlyExitCountsWhereSegmentsEnd) {
  // Segment {0} can only leave from state 0 early; segment {0, 20} all but surely skips from
  // state 0 to state 2 and leaves by state 2's skip (any other path is e^-50 less likely). So
  // state 0 is left once early and skipped from once: leave 1/2, skip 1/2, no stay, no next.
  LeftRightHmm h = early_exit_hmm();
  const double ll = baum_welch_step(h, {row({0.0}), row({0.0, 20.0})}, 1e-3);
  const double expected = std::log(phi(0.0) * 0.2) + std::log(phi(0.0) * 0.2 * phi(0.0) * 0.2);
  EXPECT_NEAR(ll, expected, 1e-9);
  EXPECT_NEAR(h.states[0].leave, 0.5, 1e-9);
  EXPECT_NEAR(h.states[0].skip, 0.5, 1e-9);
  EXPECT_NEAR(h.states[0].stay, 0.0, 1e-9);
  EXPECT_NEAR(h.states[0].next, 0.0, 1e-9);
  EXPECT_NEAR(h.states[2].skip, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(h.states[2].leave, 0.0);
}

TEST(BaumWelch, EarlyExitStartsAsATenthOfLeavingTheState) {
  // Segments of 12 frames over 4 states: 3 frames a state, stay 2/3. States 0 and 1 split the
  // other 1/3 as next 0.8, skip 0.1, early exit 0.1; the last two keep the chain's exits.
  const std::vector<Eigen::MatrixXd> segments(3, Eigen::MatrixXd::Zero(1, 12));
  HmmTrainingOptions options;
  options.states = 4;
  options.early_exit = true;
  const LeftRightHmm h = segmental_initialisation(segments, options);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(h.states[i].stay, 2.0 / 3.0, 1e-12);
    EXPECT_NEAR(h.states[i].next, 0.8 / 3.0, 1e-12);
    EXPECT_NEAR(h.states[i].skip, 0.1 / 3.0, 1e-12);
    EXPECT_NEAR(h.states[i].leave, 0.1 / 3.0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(h.states[2].leave, 0.0);
  EXPECT_NEAR(h.states[3].next, 1.0 / 3.0, 1e-12);
  options.early_exit = false;
  for (const auto& s : segmental_initialisation(segments, options).states) {
    EXPECT_DOUBLE_EQ(s.leave, 0.0);
  }
}

TEST(BaumWelch, EarlyExitKeepsSegmentsShorterThanTheChain) {
  auto segments = two_level_segments();
  segments.push_back(Eigen::MatrixXd::Zero(1, 2));
  HmmTrainingOptions options;
  options.states = 6;
  options.early_exit = true;
  HmmTrainingReport report;
  train_left_right_hmm(segments, options, &report);
  EXPECT_EQ(report.segments_skipped, 0);
  EXPECT_EQ(report.segments_used, 61);
}

TEST(DurationFloor, ShortestPathIsTheFloorOfTheTenthPercentile) {
  // Twenty segments of 11..30 frames: the 10th percentile (index 2 of 20 sorted) is 13 frames.
  std::vector<Eigen::Index> lengths;
  for (Eigen::Index n = 30; n >= 11; --n) lengths.push_back(n);
  HmmTrainingOptions options;
  options.duration_floor = 0.8;  // 10.4 frames: a shortest path of 10 needs 19 states
  EXPECT_EQ(states_for_duration_floor(lengths, options), 19);
  EXPECT_EQ(LeftRightHmm{std::vector<GaussianState>(19)}.minimum_length(), 10);
  options.max_states = 12;
  EXPECT_EQ(states_for_duration_floor(lengths, options), 12);
}

TEST(DurationFloor, NeverFewerThanTheDefaultStatesAndOffAtZero) {
  const std::vector<Eigen::Index> short_segments(10, 4);
  HmmTrainingOptions options;
  options.duration_floor = 0.5;
  EXPECT_EQ(states_for_duration_floor(short_segments, options), 6);
  options.duration_floor = 0.0;
  EXPECT_EQ(states_for_duration_floor({100, 200}, options), 6);
}

}  // namespace
