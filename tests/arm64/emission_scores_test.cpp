// The recogniser's per-state quadratic forms (NEON in the aarch64 build, under qemu-aarch64;
// natively the portable loop over 32-bit weights) held bit for bit to the portable 64-bit
// definition: every dimension around the four-lane step, features and means at the clamp's
// extremes (squares above 2^32), and features and models like the trained ones.
#include "algorithms/recognition/emission_scores.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace handgrid::recognition {
namespace {

struct Model {
  std::vector<std::int32_t> means;
  std::vector<std::uint32_t> weights;
};

void expect_equal_to_portable(const std::vector<std::int32_t>& xq, const Model& model,
                              int dimension, const std::string& what) {
  const int states = static_cast<int>(model.means.size()) / dimension;
  const std::vector<std::int64_t> wide(model.weights.begin(), model.weights.end());
  std::vector<std::int64_t> ours(states, 7), portable_forms(states, 9);
  quadratic_forms(xq.data(), model.means.data(), model.weights.data(), dimension, states,
                  ours.data());
  portable::quadratic_forms(xq.data(), model.means.data(), wide.data(), dimension, states,
                            portable_forms.data());
  EXPECT_EQ(ours, portable_forms) << what << ", " << quadratic_forms_variant();
}

TEST(EmissionKernels, EachTargetRunsItsVariant) {
#if defined(__aarch64__)
  EXPECT_STREQ(quadratic_forms_variant(), "neon");
#else
  EXPECT_STREQ(quadratic_forms_variant(), "portable");
#endif
}

TEST(EmissionKernels, EveryDimensionAtTheClampsEqualsThePortableForms) {
  // Features and means anywhere in +-2^16 (differences to 2^17, squares to 2^34) and weights
  // to 2^20: every product and sum stays within int64, as with trained variances.
  std::mt19937 rng(4);
  std::uniform_int_distribution<std::int32_t> value(-(1 << 16), 1 << 16);
  std::uniform_int_distribution<std::uint32_t> weight(0, 1u << 20);
  for (int dimension = 1; dimension <= kMaxFixedDimension; ++dimension) {
    const int states = 1 + dimension % 5;
    Model model;
    for (int i = 0; i < states * dimension; ++i) {
      model.means.push_back(value(rng));
      model.weights.push_back(weight(rng));
    }
    std::vector<std::int32_t> xq(dimension);
    for (std::int32_t& x : xq) x = value(rng);
    expect_equal_to_portable(xq, model, dimension, "dimension " + std::to_string(dimension));
    // Opposite extremes: every difference is +-2^17.
    for (int k = 0; k < dimension; ++k) xq[k] = k % 2 ? 1 << 16 : -(1 << 16);
    for (int i = 0; i < states * dimension; ++i) model.means[i] = -xq[i % dimension];
    expect_equal_to_portable(xq, model, dimension, "extremes " + std::to_string(dimension));
  }
}

TEST(EmissionKernels, TrainedLikeModelsEqualThePortableForms) {
  // Normalised features in 1/256 (mostly within +-3), means likewise, variances between the
  // training floor 0.2 and 4 as weights 0.5 / variance in 1/65536; the recogniser's sizes.
  std::mt19937 rng(12);
  std::normal_distribution<double> feature(0.0, 1.5);
  std::uniform_real_distribution<double> variance(0.2, 4.0);
  for (const int dimension : {6, 10, 12, 18}) {
    Model model;
    const int states = 120;
    for (int i = 0; i < states * dimension; ++i) {
      model.means.push_back(static_cast<std::int32_t>(std::lround(feature(rng) * 256)));
      model.weights.push_back(
          static_cast<std::uint32_t>(std::llround(0.5 / variance(rng) * 65536)));
    }
    for (int frame = 0; frame < 20; ++frame) {
      std::vector<std::int32_t> xq(dimension);
      for (std::int32_t& x : xq) x = static_cast<std::int32_t>(std::lround(feature(rng) * 256));
      expect_equal_to_portable(
          xq, model, dimension,
          "dimension " + std::to_string(dimension) + ", frame " + std::to_string(frame));
    }
  }
}

}  // namespace
}  // namespace handgrid::recognition
