// Online Viterbi decoding with a fixed lag: after frame t has been scored, the best path so far
// is traced back lag frames and the action it holds at frame t - lag is final. Latency is
// exactly lag frames; with a lag at least the sequence length it equals offline Viterbi.
#pragma once

#include "algorithms/recognition/ring_queue.hpp"
#include "algorithms/recognition/trellis.hpp"
#include "algorithms/recognition/viterbi_step.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace handgrid::recognition {

struct LagDecision {
  long long frame = 0;
  int action = 0;  // index in the composite model's actions (a variant's own index)
  int state = 0;   // trellis state on the best path
  // Score of the best path minus that of the best path holding another action at this frame,
  // in nats: a max-product stand-in for the log posterior odds, infinite when nothing else fits.
  double margin_nats = 0.0;
};

template <typename Score>
class FixedLagDecoder {
 public:
  FixedLagDecoder(const Trellis<Score>& trellis, int lag_frames);

  int lag_frames() const { return lag_; }
  // Scores one frame; returns the decision for frame (frames pushed - 1 - lag) once there is one.
  std::optional<LagDecision> push(const std::vector<Score>& emission);
  // Decisions for the frames still inside the lag, in order; the decoder is then reset.
  std::vector<LagDecision> finish();

 private:
  // Decision for the frame `depth` frames before the newest, given per-state origin tracing.
  LagDecision decide(int depth);

  const Trellis<Score>& trellis_;
  int lag_;
  ViterbiStep<Score> step_;
  RingQueue<std::vector<std::int16_t>> backpointers_;  // newest last, at most lag
  long long frames_ = 0;
  long long decided_ = 0;
  std::vector<int> origin_;
};

// Offline Viterbi over all frames of emission scores; the best state sequence.
template <typename Score>
std::vector<int> viterbi_states(const Trellis<Score>& trellis,
                                const std::vector<std::vector<Score>>& emissions);

}  // namespace handgrid::recognition
