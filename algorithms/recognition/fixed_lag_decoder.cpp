#include "algorithms/recognition/fixed_lag_decoder.hpp"

#include <limits>
#include <numeric>

namespace handgrid::recognition {

template <typename Score>
FixedLagDecoder<Score>::FixedLagDecoder(const Trellis<Score>& trellis, int lag_frames)
    : trellis_(trellis), lag_(lag_frames), step_(trellis), origin_(trellis.states()) {}

template <typename Score>
LagDecision FixedLagDecoder<Score>::decide(int depth) {
  // Trace every state's best path back `depth` frames at once: O(states x depth).
  std::iota(origin_.begin(), origin_.end(), 0);
  const int stored = static_cast<int>(backpointers_.size());
  for (int k = 0; k < depth; ++k) {
    const std::vector<std::int16_t>& bp = backpointers_[stored - 1 - k];
    for (int& o : origin_) o = bp[o];
  }
  const std::vector<Score>& delta = step_.delta();
  const int best = step_.best_state();
  LagDecision d;
  d.frame = frames_ - 1 - depth;
  d.state = origin_[best];
  d.action = trellis_.action_of[d.state];
  Score rival = ScoreTraits<Score>::minus_infinity();
  for (int s = 0; s < trellis_.states(); ++s) {
    const int label = trellis_.label[trellis_.action_of[origin_[s]]];
    if (label != trellis_.label[d.action] && delta[s] > rival) rival = delta[s];
  }
  d.margin_nats =
      rival == ScoreTraits<Score>::minus_infinity()
          ? std::numeric_limits<double>::infinity()
          : ScoreTraits<Score>::to_nats(delta[best]) - ScoreTraits<Score>::to_nats(rival);
  return d;
}

template <typename Score>
std::optional<LagDecision> FixedLagDecoder<Score>::push(const std::vector<Score>& emission) {
  if (frames_ == 0) {
    step_.start(emission);
  } else {
    step_.advance(emission, backpointers_.push_slot());
    if (static_cast<int>(backpointers_.size()) > lag_) backpointers_.pop_front();
  }
  ++frames_;
  if (frames_ - 1 - decided_ < lag_) return std::nullopt;
  ++decided_;
  return decide(lag_);
}

template <typename Score>
std::vector<LagDecision> FixedLagDecoder<Score>::finish() {
  std::vector<LagDecision> out;
  while (decided_ < frames_) {
    out.push_back(decide(static_cast<int>(frames_ - 1 - decided_)));
    ++decided_;
  }
  backpointers_.clear();
  frames_ = decided_ = 0;
  return out;
}

template <typename Score>
std::vector<int> viterbi_states(const Trellis<Score>& trellis,
                                const std::vector<std::vector<Score>>& emissions) {
  if (emissions.empty()) return {};
  ViterbiStep<Score> step(trellis);
  std::vector<std::vector<std::int16_t>> backpointers(emissions.size());
  step.start(emissions[0]);
  for (std::size_t t = 1; t < emissions.size(); ++t) step.advance(emissions[t], backpointers[t]);
  std::vector<int> states(emissions.size());
  int s = step.best_state();
  for (std::size_t t = emissions.size(); t-- > 0;) {
    states[t] = s;
    if (t > 0) s = backpointers[t][s];
  }
  return states;
}

template class FixedLagDecoder<double>;
template class FixedLagDecoder<std::int32_t>;
template std::vector<int> viterbi_states<double>(const Trellis<double>&,
                                                 const std::vector<std::vector<double>>&);
template std::vector<int> viterbi_states<std::int32_t>(
    const Trellis<std::int32_t>&, const std::vector<std::vector<std::int32_t>>&);

}  // namespace handgrid::recognition
