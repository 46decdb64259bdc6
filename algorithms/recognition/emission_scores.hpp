// Per-frame log emission scores of every state of a composite HMM, in the two arithmetics the
// decoders run in. The fixed-point one is the run-time path: features quantised to 1/256, the
// quadratic form in 64-bit integers, scores in 1/1024 nat (trellis.hpp). A state with a Gaussian
// mixture has one row (mean, weights, normaliser with the log component weight) per component,
// and its score is the log-sum-exp of its rows' scores: in fixed point the larger of two plus a
// correction looked up in a table, integers only.
#pragma once

#include "algorithms/recognition/composite_hmm.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace handgrid::recognition {

class FloatEmissionScores {
 public:
  explicit FloatEmissionScores(const CompositeHmm& model);
  // x is a normalised feature vector; out gets one score per trellis state.
  void compute(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<double>& out) const;

 private:
  // Per component (row): the state's rows are first_row_[i] up to first_row_[i + 1].
  std::vector<Eigen::VectorXd> mean_;
  std::vector<Eigen::VectorXd> half_inverse_variance_;
  std::vector<double> log_normaliser_;
  std::vector<std::size_t> first_row_;
};

inline constexpr int kFeatureFractionBits = 8;  // features and means in 1/256
inline constexpr int kWeightFractionBits = 16;  // 0.5 / variance in 1/65536
// Bounds the 64-bit quadratic form (and a stack buffer) for any variance above 1e-3.
inline constexpr int kMaxFixedDimension = 64;

class FixedEmissionScores {
 public:
  explicit FixedEmissionScores(const CompositeHmm& model);
  void compute(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<std::int32_t>& out) const;
  int dimension() const { return dimension_; }
  // log(exp(a) + exp(b)) in score units, rounded to within a unit or two.
  std::int32_t log_sum(std::int32_t a, std::int32_t b) const;

 private:
  int dimension_ = 0;
  // A row per mixture component (one for a single Gaussian); state i's rows are first_row_[i]
  // up to first_row_[i + 1].
  std::vector<std::int32_t> mean_;    // rows x dimension
  std::vector<std::int64_t> weight_;  // rows x dimension
  // weight_ again when every weight fits in 32 bits (any variance above 8e-6; training floors
  // variances far above that), for quadratic_forms; empty otherwise.
  std::vector<std::uint32_t> narrow_weight_;
  std::vector<std::int32_t> log_normaliser_;  // per row, its log component weight included
  std::vector<int> state_of_row_;
  std::vector<int> first_row_;
  // log(1 + exp(-gap)) in score units for gaps of kCorrectionStepUnits * index score units, up
  // to where it rounds to 0.
  static constexpr int kCorrectionStepUnits = 4;
  std::vector<std::int16_t> log_sum_correction_;
};

// The per-row quadratic forms of the fixed-point scores: quadratic[i] is the sum over
// k < dimension of (xq[k] - means[i * dimension + k])^2 * weights[i * dimension + k] in 64 bits,
// for features and means within +-2^16 (as FixedEmissionScores clamps them). On AArch64 NEON
// (emission_scores_neon.cpp), elsewhere the portable loop; both equal portable::quadratic_forms
// while its products and sums stay within int64, as they do for trained variances.
void quadratic_forms(const std::int32_t* xq, const std::int32_t* means,
                     const std::uint32_t* weights, int dimension, int states,
                     std::int64_t* quadratic);

// The plain definition, with weights of any size.
namespace portable {
void quadratic_forms(const std::int32_t* xq, const std::int32_t* means, const std::int64_t* weights,
                     int dimension, int states, std::int64_t* quadratic);
}  // namespace portable

// Which variant quadratic_forms runs in this build: "neon" or "portable".
const char* quadratic_forms_variant();

}  // namespace handgrid::recognition
