// Gaussian-mixture emissions (issue 5): the density worked out by hand, Baum-Welch and its
// k-means start on data of a known two-component state, and the fixed-point scores' integer
// log-sum-exp against the exact one.
#include "algorithms/recognition/baum_welch.hpp"
#include "algorithms/recognition/emission_scores.hpp"
#include "algorithms/recognition/left_right_hmm.hpp"
#include "algorithms/recognition/trellis.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace {

using namespace handgrid;
using namespace handgrid::recognition;

GaussianComponent component(double weight, Eigen::VectorXd mean, Eigen::VectorXd variance) {
  return {weight, std::move(mean), std::move(variance)};
}

TEST(MixtureEmission, DensityIsTheWeightedSumOfTheComponents) {
  LeftRightHmm h;
  h.states.resize(1);
  h.states[0].stay = 0.5;
  h.states[0].next = 0.5;
  set_mixture(h.states[0],
              {component(0.3, Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(1.0, 4.0)),
               component(0.7, Eigen::Vector2d(2.0, -1.0), Eigen::Vector2d(4.0, 0.25))});
  // At x = (1, 0): component 0 has z = (1, -0.5) with sigmas (1, 2), component 1 z = (-0.5, 2)
  // with sigmas (2, 0.5); each density is exp(-|z|^2 / 2) / (2 pi sigma_1 sigma_2).
  const double first = std::exp(-0.5 * 1.25) / (2.0 * std::numbers::pi * 2.0);
  const double second = std::exp(-0.5 * 4.25) / (2.0 * std::numbers::pi * 1.0);
  EXPECT_NEAR(h.log_emission(0, Eigen::Vector2d(1.0, 0.0)), std::log(0.3 * first + 0.7 * second),
              1e-12);
  // The state's moments: mean 0.3 * 0 + 0.7 * 2 = 1.4 in the first dimension, and variance
  // 0.3 * (1 + 0) + 0.7 * (4 + 4) - 1.4^2 = 3.94.
  EXPECT_NEAR(h.states[0].mean[0], 1.4, 1e-12);
  EXPECT_NEAR(h.states[0].variance[0], 3.94, 1e-12);
  EXPECT_EQ(h.states[0].components(), 2);
}

TEST(MixtureEmission, OneComponentIsThePlainGaussian) {
  GaussianState s;
  set_mixture(s, {component(1.0, Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(3.0, 4.0))});
  EXPECT_TRUE(s.mixture.empty());
  EXPECT_EQ(s.mean, Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(s.variance, Eigen::Vector2d(3.0, 4.0));
}

// Segments of two states: the first third of each segment from an even mixture of levels -2
// and 2 (spread 0.3), the rest near 6 (spread 0.5).
std::vector<Eigen::MatrixXd> bimodal_segments() {
  std::mt19937 rng(5);
  std::normal_distribution<double> narrow(0.0, 0.3), wide(0.0, 0.5);
  std::bernoulli_distribution upper(0.5);
  std::vector<Eigen::MatrixXd> segments;
  for (int k = 0; k < 80; ++k) {
    const int frames = 30 + k % 12;
    Eigen::MatrixXd x(1, frames);
    for (int t = 0; t < frames; ++t) {
      x(0, t) = 3 * t < frames ? (upper(rng) ? 2.0 : -2.0) + narrow(rng) : 6.0 + wide(rng);
    }
    segments.push_back(x);
  }
  return segments;
}

TEST(MixtureTraining, KMeansStartFindsBothLevels) {
  HmmTrainingOptions options;
  options.states = 2;
  options.variance_floor = 1e-3;
  options.mixtures = 2;
  const LeftRightHmm h = segmental_initialisation(bimodal_segments(), options);
  ASSERT_EQ(h.states[0].components(), 2);
  std::vector<double> means = {h.states[0].mixture[0].mean[0], h.states[0].mixture[1].mean[0]};
  std::sort(means.begin(), means.end());
  // The even split puts a few frames of the 6 level into the first state: roughly, not exactly.
  EXPECT_NEAR(means[0], -2.0, 0.3);
  EXPECT_GT(means[1], 1.7);
}

TEST(MixtureTraining, BaumWelchRecoversWeightsMeansAndVariances) {
  HmmTrainingOptions options;
  options.states = 2;
  options.variance_floor = 1e-3;
  options.mixtures = 2;
  HmmTrainingReport report;
  const LeftRightHmm h = train_left_right_hmm(bimodal_segments(), options, &report);
  EXPECT_TRUE(report.converged);
  ASSERT_EQ(h.states[0].components(), 2);
  const auto& m = h.states[0].mixture;
  const int low = m[0].mean[0] < m[1].mean[0] ? 0 : 1;
  EXPECT_NEAR(m[low].mean[0], -2.0, 0.1);
  EXPECT_NEAR(m[1 - low].mean[0], 2.0, 0.1);
  EXPECT_NEAR(m[low].variance[0], 0.09, 0.03);
  EXPECT_NEAR(m[1 - low].variance[0], 0.09, 0.03);
  EXPECT_NEAR(m[low].weight, 0.5, 0.07);
  EXPECT_NEAR(m[0].weight + m[1].weight, 1.0, 1e-12);
  // The second state's level is one Gaussian in the data; both its components sit at it.
  for (const auto& c : h.states[1].mixture) EXPECT_NEAR(c.mean[0], 6.0, 0.5);

  HmmTrainingOptions single = options;
  single.mixtures = 1;
  HmmTrainingReport single_report;
  const LeftRightHmm g = train_left_right_hmm(bimodal_segments(), single, &single_report);
  EXPECT_TRUE(g.states[0].mixture.empty());
  EXPECT_GT(report.log_likelihood_per_frame, single_report.log_likelihood_per_frame + 0.3);
}

TEST(MixtureTraining, LikelihoodNeverDecreases) {
  HmmTrainingOptions options;
  options.states = 3;
  options.variance_floor = 1e-3;
  options.mixtures = 3;
  const auto segments = bimodal_segments();
  LeftRightHmm h = segmental_initialisation(segments, options);
  double previous = -1e300;
  for (int i = 0; i < 8; ++i) {
    const double ll = baum_welch_step(h, segments, options.variance_floor);
    EXPECT_GE(ll, previous - 1e-6);
    previous = ll;
  }
}

TEST(MixtureTraining, VarianceFloorHoldsForEveryComponent) {
  auto segments = bimodal_segments();
  HmmTrainingOptions options;
  options.states = 2;
  options.variance_floor = 0.5;
  options.mixtures = 2;
  const LeftRightHmm h = train_left_right_hmm(segments, options);
  for (const auto& s : h.states) {
    for (const auto& c : s.mixture) EXPECT_GE(c.variance[0], 0.5);
  }
}

TEST(FixedLogSum, MatchesTheExactSumToAUnit) {
  CompositeHmm m;
  m.actions.push_back({Action::idle, {}, {}});
  m.actions[0].hmm.states.resize(1);
  m.actions[0].hmm.states[0].mean = Eigen::VectorXd::Zero(1);
  m.actions[0].hmm.states[0].variance = Eigen::VectorXd::Ones(1);
  const FixedEmissionScores scores(m);
  // log(2) nats is 709.78 units.
  EXPECT_EQ(scores.log_sum(0, 0), 710);
  EXPECT_EQ(scores.log_sum(-5000, -5000), -5000 + 710);
  // A gap of 1024 units (1 nat): 1024 * log(1 + 1/e) = 320.7 above the larger.
  EXPECT_NEAR(scores.log_sum(2000, 976), 2000 + 320.7, 1.5);
  EXPECT_NEAR(scores.log_sum(976, 2000), 2000 + 320.7, 1.5);
  // Far apart the smaller one adds nothing.
  EXPECT_EQ(scores.log_sum(100, -20000), 100);
  const std::int32_t impossible = ScoreTraits<std::int32_t>::minus_infinity();
  EXPECT_EQ(scores.log_sum(impossible, 7), 7);
}

TEST(FixedEmissionScores, MixtureScoresFollowTheFloatOnes) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> uniform(-2.0, 2.0), var(0.3, 2.0), weight(0.1, 1.0);
  // Features and means on the fixed-point grid (1/256), so that what is left is the
  // arithmetic: rounded weights and normalisers, the shift, and the log-sum table.
  const auto spread = [&](std::mt19937& r) { return std::round(uniform(r) * 256.0) / 256.0; };
  CompositeHmm m;
  m.actions.push_back({Action::idle, {}, {}});
  for (int i = 0; i < 4; ++i) {
    GaussianState s;
    std::vector<GaussianComponent> components;
    double total = 0.0;
    for (int c = 0; c < 1 + i; ++c) {
      GaussianComponent g{weight(rng), Eigen::VectorXd(5), Eigen::VectorXd(5)};
      for (int k = 0; k < 5; ++k) {
        g.mean[k] = spread(rng);
        g.variance[k] = var(rng);
      }
      total += g.weight;
      components.push_back(g);
    }
    for (auto& g : components) g.weight /= total;
    set_mixture(s, components);
    m.actions[0].hmm.states.push_back(s);
  }
  const FloatEmissionScores reference(m);
  const FixedEmissionScores fixed(m);
  std::vector<double> float_scores;
  std::vector<std::int32_t> fixed_scores;
  for (int n = 0; n < 200; ++n) {
    Eigen::VectorXd x(5);
    for (int k = 0; k < 5; ++k) x[k] = 2.0 * spread(rng);
    reference.compute(x, float_scores);
    fixed.compute(x, fixed_scores);
    ASSERT_EQ(fixed_scores.size(), 4u);
    for (int i = 0; i < 4; ++i) {
      // The float reference against the density itself.
      EXPECT_NEAR(float_scores[i], m.actions[0].hmm.log_emission(i, x), 1e-9);
      // A unit each for the normaliser, the shift and the table per added component.
      EXPECT_NEAR(fixed_scores[i], float_scores[i] * kFixedUnitsPerNat, 2.0 + 1.5 * i);
    }
  }
}

}  // namespace
