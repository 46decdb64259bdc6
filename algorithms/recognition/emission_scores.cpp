#include "algorithms/recognition/emission_scores.hpp"

#include "algorithms/recognition/trellis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace handgrid::recognition {

namespace {

// Of component c of a state, with its log weight (0 for a single Gaussian).
double log_normaliser(const GaussianState& s, int c) {
  const Eigen::VectorXd& variance = s.component_variance(c);
  return std::log(s.component_weight(c)) -
         0.5 * (variance.array().log().sum() +
                static_cast<double>(variance.size()) * std::log(2.0 * std::numbers::pi));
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
      first_row_.push_back(mean_.size());
      for (int c = 0; c < s.components(); ++c) {
        mean_.push_back(s.component_mean(c));
        half_inverse_variance_.push_back((0.5 / s.component_variance(c).array()).matrix());
        log_normaliser_.push_back(log_normaliser(s, c));
      }
    }
  }
  first_row_.push_back(mean_.size());
}

void FloatEmissionScores::compute(const Eigen::Ref<const Eigen::VectorXd>& x,
                                  std::vector<double>& out) const {
  const auto row_score = [&](std::size_t r) {
    return log_normaliser_[r] -
           ((x - mean_[r]).array().square() * half_inverse_variance_[r].array()).sum();
  };
  out.resize(first_row_.size() - 1);
  for (std::size_t i = 0; i + 1 < first_row_.size(); ++i) {
    double score = row_score(first_row_[i]);
    for (std::size_t r = first_row_[i] + 1; r < first_row_[i + 1]; ++r) {
      score = log_sum_exp(score, row_score(r));
    }
    out[i] = score;
  }
}

FixedEmissionScores::FixedEmissionScores(const CompositeHmm& model) {
  dimension_ = model.dimension();
  if (dimension_ > kMaxFixedDimension) {
    throw std::invalid_argument("FixedEmissionScores: too many feature dimensions");
  }
  for (const ActionHmm& a : model.actions) {
    for (const GaussianState& s : a.hmm.states) {
      first_row_.push_back(static_cast<int>(log_normaliser_.size()));
      for (int c = 0; c < s.components(); ++c) {
        for (int k = 0; k < dimension_; ++k) {
          mean_.push_back(static_cast<std::int32_t>(quantise(s.component_mean(c)[k])));
          weight_.push_back(static_cast<std::int64_t>(
              std::llround(0.5 / s.component_variance(c)[k] * (1 << kWeightFractionBits))));
        }
        log_normaliser_.push_back(ScoreTraits<std::int32_t>::from_nats(log_normaliser(s, c)));
        state_of_row_.push_back(static_cast<int>(first_row_.size()) - 1);
      }
    }
  }
  first_row_.push_back(static_cast<int>(log_normaliser_.size()));
  for (int index = 0;; ++index) {
    const double gap_nats = index * kCorrectionStepUnits / kFixedUnitsPerNat;
    const long correction = std::lround(std::log1p(std::exp(-gap_nats)) * kFixedUnitsPerNat);
    if (correction == 0) break;
    log_sum_correction_.push_back(static_cast<std::int16_t>(correction));
  }
  if (std::all_of(weight_.begin(), weight_.end(), [](std::int64_t w) {
        return w >= 0 && w <= std::numeric_limits<std::uint32_t>::max();
      })) {
    narrow_weight_.assign(weight_.begin(), weight_.end());
  }
}

void FixedEmissionScores::compute(const Eigen::Ref<const Eigen::VectorXd>& x,
                                  std::vector<std::int32_t>& out) const {
  // diff^2 is in 2^-16, the weight in 2^-16: the product is in 2^-32 nat, and a score unit is
  // 2^-10 nat, so the sum is shifted right by 22.
  constexpr int kShift = 2 * kFeatureFractionBits + kWeightFractionBits - 10;
  std::int32_t xq[kMaxFixedDimension];
  for (int k = 0; k < dimension_; ++k) xq[k] = static_cast<std::int32_t>(quantise(x[k]));
  const int rows = static_cast<int>(log_normaliser_.size());
  // The quadratic forms are formed in blocks on the stack: this runs every frame and allocates
  // nothing once `out` is sized.
  out.resize(first_row_.size() - 1);
  constexpr int kBlock = 64;
  std::int64_t quadratic[kBlock];
  for (int first = 0; first < rows; first += kBlock) {
    const int count = std::min(kBlock, rows - first);
    const std::size_t offset = static_cast<std::size_t>(first) * dimension_;
    if (!narrow_weight_.empty()) {
      quadratic_forms(xq, &mean_[offset], &narrow_weight_[offset], dimension_, count, quadratic);
    } else {
      portable::quadratic_forms(xq, &mean_[offset], &weight_[offset], dimension_, count, quadratic);
    }
    for (int j = 0; j < count; ++j) {
      const int row = first + j;
      const std::int64_t score = log_normaliser_[row] - (quadratic[j] >> kShift);
      const auto clamped = static_cast<std::int32_t>(
          std::max<std::int64_t>(score, ScoreTraits<std::int32_t>::minus_infinity()));
      const int state = state_of_row_[row];
      // A state's later components add to its first one's score.
      out[state] = row == first_row_[state] ? clamped : log_sum(out[state], clamped);
    }
  }
}

std::int32_t FixedEmissionScores::log_sum(std::int32_t a, std::int32_t b) const {
  const std::int32_t top = std::max(a, b);
  const std::int64_t gap = std::int64_t{top} - std::min(a, b);
  const std::int64_t index = (gap + kCorrectionStepUnits / 2) / kCorrectionStepUnits;
  if (index >= static_cast<std::int64_t>(log_sum_correction_.size())) return top;
  return top + log_sum_correction_[static_cast<std::size_t>(index)];
}

namespace {

// The one definition of the quadratic forms, for the wide weights and the narrow ones alike.
template <typename Weight>
void quadratic_forms_of(const std::int32_t* xq, const std::int32_t* means, const Weight* weights,
                        int dimension, int states, std::int64_t* quadratic) {
  for (int i = 0; i < states; ++i) {
    const std::int32_t* m = means + static_cast<std::size_t>(i) * dimension;
    const Weight* w = weights + static_cast<std::size_t>(i) * dimension;
    std::int64_t sum = 0;
    for (int k = 0; k < dimension; ++k) {
      const std::int64_t diff = std::int64_t{xq[k]} - m[k];
      sum += diff * diff * static_cast<std::int64_t>(w[k]);
    }
    quadratic[i] = sum;
  }
}

}  // namespace

namespace portable {

void quadratic_forms(const std::int32_t* xq, const std::int32_t* means, const std::int64_t* weights,
                     int dimension, int states, std::int64_t* quadratic) {
  quadratic_forms_of(xq, means, weights, dimension, states, quadratic);
}

}  // namespace portable

#if !defined(__ARM_NEON)

const char* quadratic_forms_variant() { return "portable"; }

void quadratic_forms(const std::int32_t* xq, const std::int32_t* means,
                     const std::uint32_t* weights, int dimension, int states,
                     std::int64_t* quadratic) {
  quadratic_forms_of(xq, means, weights, dimension, states, quadratic);
}

#endif

}  // namespace handgrid::recognition
