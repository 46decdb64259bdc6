// One frame of the Viterbi recursion over a trellis, shared by the offline and the fixed-lag
// decoder and by both arithmetics, so that they differ only in their numbers.
#pragma once

#include "algorithms/recognition/trellis.hpp"

#include <cstdint>
#include <vector>

namespace handgrid::recognition {

template <typename Score>
class ViterbiStep {
 public:
  explicit ViterbiStep(const Trellis<Score>& trellis);

  // The first frame: each action may start in its first state.
  void start(const std::vector<Score>& emission);
  // A later frame; backpointer[s] receives the best predecessor of state s.
  void advance(const std::vector<Score>& emission, std::vector<std::int16_t>& backpointer);

  const std::vector<Score>& delta() const { return delta_; }
  int best_state() const;

 private:
  // Keeps the best score at 0 so that integer scores never drift towards their limits.
  void renormalise();

  const Trellis<Score>& trellis_;
  std::vector<Score> delta_, next_delta_;
  std::vector<Score> exit_score_;
  std::vector<int> exit_state_;
};

}  // namespace handgrid::recognition
