#include "algorithms/recognition/viterbi_step.hpp"

#include <algorithm>
#include <type_traits>

namespace handgrid::recognition {

namespace {

template <typename Score>
Score add(Score a, Score b) {
  if constexpr (std::is_same_v<Score, double>) {
    return a + b;
  } else {
    const Score floor = ScoreTraits<Score>::minus_infinity();
    return std::max<Score>(a + b, floor);
  }
}

}  // namespace

template <typename Score>
ViterbiStep<Score>::ViterbiStep(const Trellis<Score>& trellis)
    : trellis_(trellis),
      delta_(trellis.states(), ScoreTraits<Score>::minus_infinity()),
      next_delta_(trellis.states()),
      exit_score_(trellis.actions()),
      exit_state_(trellis.actions()) {}

template <typename Score>
void ViterbiStep<Score>::start(const std::vector<Score>& emission) {
  std::fill(delta_.begin(), delta_.end(), ScoreTraits<Score>::minus_infinity());
  for (int a = 0; a < trellis_.actions(); ++a) {
    const int s = trellis_.first_state[a];
    delta_[s] = add(trellis_.initial[a], emission[s]);
  }
  renormalise();
}

template <typename Score>
void ViterbiStep<Score>::advance(const std::vector<Score>& emission,
                                 std::vector<std::int16_t>& backpointer) {
  const Score minus_inf = ScoreTraits<Score>::minus_infinity();
  const int n_actions = trellis_.actions();
  const int n_states = trellis_.states();
  backpointer.resize(n_states);
  for (int a = 0; a < n_actions; ++a) {
    const int begin = trellis_.first_state[a];
    const int end = a + 1 < n_actions ? trellis_.first_state[a + 1] : n_states;
    Score best = minus_inf;
    int best_s = begin;
    for (int s = begin; s < end; ++s) {
      const Score v = add(delta_[s], trellis_.exit[s]);
      if (v > best) {
        best = v;
        best_s = s;
      }
    }
    exit_score_[a] = best;
    exit_state_[a] = best_s;
  }
  for (int s = 0; s < n_states; ++s) {
    const int a = trellis_.action_of[s];
    Score best = add(delta_[s], trellis_.stay[s]);
    int from = s;
    if (s > trellis_.first_state[a]) {
      const Score v = add(delta_[s - 1], trellis_.next[s - 1]);
      if (v > best) {
        best = v;
        from = s - 1;
      }
    }
    if (s > trellis_.first_state[a] + 1) {
      const Score v = add(delta_[s - 2], trellis_.skip[s - 2]);
      if (v > best) {
        best = v;
        from = s - 2;
      }
    }
    if (s == trellis_.first_state[a]) {
      for (int p = 0; p < n_actions; ++p) {
        const Score v = add(exit_score_[p], trellis_.transition[p * n_actions + a]);
        if (v > best) {
          best = v;
          from = exit_state_[p];
        }
      }
    }
    next_delta_[s] = add(best, emission[s]);
    backpointer[s] = static_cast<std::int16_t>(from);
  }
  delta_.swap(next_delta_);
  renormalise();
}

template <typename Score>
int ViterbiStep<Score>::best_state() const {
  return static_cast<int>(std::max_element(delta_.begin(), delta_.end()) - delta_.begin());
}

template <typename Score>
void ViterbiStep<Score>::renormalise() {
  const Score top = delta_[best_state()];
  if (top == ScoreTraits<Score>::minus_infinity()) return;
  for (Score& d : delta_) {
    if (d != ScoreTraits<Score>::minus_infinity()) d = add<Score>(d, -top);
  }
}

template class ViterbiStep<double>;
template class ViterbiStep<std::int32_t>;

}  // namespace handgrid::recognition
