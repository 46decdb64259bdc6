#include "algorithms/recognition/emission_scores.hpp"

#include "algorithms/recognition/trellis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace handgrid::recognition {

namespace {

double log_normaliser(const GaussianState& s) {
  return -0.5 * (s.variance.array().log().sum() +
                 static_cast<double>(s.mean.size()) * std::log(2.0 * std::numbers::pi));
}

// A feature far outside anything trained on is clamped so that its square stays within int64.
constexpr std::int64_t kMaxFeatureUnits = std::int64_t{1} << 16;

std::int64_t quantise(double v) {
  const double q = std::round(v * (1 << kFeatureFractionBits));
  return static_cast<std::int64_t>(
      std::clamp(q, -static_cast<double>(kMaxFeatureUnits), static_cast<double>(kMaxFeatureUnits)));
}

}  // namespace

FloatEmissionScores::FloatEmissionScores(const CompositeHmm& model) {
  for (const ActionHmm& a : model.actions) {
    for (const GaussianState& s : a.hmm.states) {
      mean_.push_back(s.mean);
      half_inverse_variance_.push_back((0.5 / s.variance.array()).matrix());
      log_normaliser_.push_back(log_normaliser(s));
    }
  }
}

void FloatEmissionScores::compute(const Eigen::Ref<const Eigen::VectorXd>& x,
                                  std::vector<double>& out) const {
  out.resize(mean_.size());
  for (std::size_t i = 0; i < mean_.size(); ++i) {
    out[i] = log_normaliser_[i] -
             ((x - mean_[i]).array().square() * half_inverse_variance_[i].array()).sum();
  }
}

FixedEmissionScores::FixedEmissionScores(const CompositeHmm& model) {
  dimension_ = model.dimension();
  if (dimension_ > kMaxFixedDimension) {
    throw std::invalid_argument("FixedEmissionScores: too many feature dimensions");
  }
  for (const ActionHmm& a : model.actions) {
    for (const GaussianState& s : a.hmm.states) {
      for (int k = 0; k < dimension_; ++k) {
        mean_.push_back(static_cast<std::int32_t>(quantise(s.mean[k])));
        weight_.push_back(static_cast<std::int64_t>(
            std::llround(0.5 / s.variance[k] * (1 << kWeightFractionBits))));
      }
      log_normaliser_.push_back(ScoreTraits<std::int32_t>::from_nats(log_normaliser(s)));
    }
  }
}

void FixedEmissionScores::compute(const Eigen::Ref<const Eigen::VectorXd>& x,
                                  std::vector<std::int32_t>& out) const {
  // diff^2 is in 2^-16, the weight in 2^-16: the product is in 2^-32 nat, and a score unit is
  // 2^-10 nat, so the sum is shifted right by 22.
  constexpr int kShift = 2 * kFeatureFractionBits + kWeightFractionBits - 10;
  std::int64_t xq[kMaxFixedDimension];
  const int d = dimension_;
  for (int k = 0; k < d; ++k) xq[k] = quantise(x[k]);
  const std::size_t states = log_normaliser_.size();
  out.resize(states);
  for (std::size_t i = 0; i < states; ++i) {
    const std::int32_t* m = &mean_[i * dimension_];
    const std::int64_t* w = &weight_[i * dimension_];
    std::int64_t quadratic = 0;
    for (int k = 0; k < d; ++k) {
      const std::int64_t diff = xq[k] - m[k];
      quadratic += diff * diff * w[k];
    }
    const std::int64_t score = log_normaliser_[i] - (quadratic >> kShift);
    out[i] = static_cast<std::int32_t>(
        std::max<std::int64_t>(score, ScoreTraits<std::int32_t>::minus_infinity()));
  }
}

}  // namespace handgrid::recognition
