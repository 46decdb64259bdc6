// A composite HMM flattened for decoding: every state of every action in one array, with log
// transition scores in the decoder's arithmetic (double nats, or integer fixed-point units).
#pragma once

#include "algorithms/recognition/composite_hmm.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace handgrid::recognition {

// Fixed-point log probabilities count 1/1024 nat; this is fine enough that rounding hardly ever
// changes a Viterbi decision, and coarse enough that a frame's scores stay far from int32 limits.
inline constexpr double kFixedUnitsPerNat = 1024.0;

template <typename Score>
struct ScoreTraits;

template <>
struct ScoreTraits<double> {
  static constexpr double minus_infinity() { return -std::numeric_limits<double>::infinity(); }
  static double from_nats(double nats) { return nats; }
  static double to_nats(double score) { return score; }
};

// Impossible is a large negative number rather than INT32_MIN so that adding three of them
// (delta + transition + emission) cannot overflow; scores are clamped back to it after each sum.
template <>
struct ScoreTraits<std::int32_t> {
  static constexpr std::int32_t minus_infinity() { return -(1 << 29); }
  static std::int32_t from_nats(double nats);
  static double to_nats(std::int32_t score) { return score / kFixedUnitsPerNat; }
};

template <typename Score>
struct Trellis {
  std::vector<int> action_of;    // per state: index in CompositeHmm::actions
  std::vector<int> first_state;  // per action
  // Per action model, its Action as an integer: variants of one action share it
  // (composite_hmm.hpp), so a decision's confidence is against the other actions only.
  std::vector<int> label;
  std::vector<Score> stay, next, skip, exit;  // per state; next/skip only within the action
  std::vector<Score> initial;                 // per action, into its first state
  std::vector<Score> transition;              // actions x actions, row = from
  int states() const { return static_cast<int>(action_of.size()); }
  int actions() const { return static_cast<int>(first_state.size()); }
};

template <typename Score>
Trellis<Score> make_trellis(const CompositeHmm& model);

}  // namespace handgrid::recognition
