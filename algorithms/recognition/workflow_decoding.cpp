#include "algorithms/recognition/workflow_decoding.hpp"

#include "algorithms/recognition/emission_scores.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

namespace handgrid::recognition {

namespace {

template <typename Score, typename Emissions>
std::vector<Action> decode_with(const CompositeHmm& hmm, const Eigen::MatrixXd& x) {
  const Trellis<Score> trellis = make_trellis<Score>(hmm);
  const Emissions emissions(hmm);
  std::vector<std::vector<Score>> scores(static_cast<std::size_t>(x.cols()));
  for (Eigen::Index t = 0; t < x.cols(); ++t) emissions.compute(x.col(t), scores[t]);
  const std::vector<int> states = viterbi_states(trellis, scores);
  std::vector<Action> actions(states.size());
  for (std::size_t t = 0; t < states.size(); ++t) {
    actions[t] = hmm.actions[trellis.action_of[states[t]]].action;
  }
  return actions;
}

// The trellis is referenced by the decoder, so a kernel must not move once built.
template <typename Score, typename Emissions>
struct Kernel {
  Trellis<Score> trellis;
  Emissions emissions;
  FixedLagDecoder<Score> decoder;
  std::vector<Score> scores;
  Kernel(const CompositeHmm& hmm, int lag)
      : trellis(make_trellis<Score>(hmm)), emissions(hmm), decoder(trellis, lag) {}
  Kernel(const Kernel&) = delete;
  Kernel& operator=(const Kernel&) = delete;
  std::optional<LagDecision> push(const Eigen::Ref<const Eigen::VectorXd>& x) {
    emissions.compute(x, scores);
    return decoder.push(scores);
  }
};

using FloatKernel = Kernel<double, FloatEmissionScores>;
using FixedKernel = Kernel<std::int32_t, FixedEmissionScores>;

}  // namespace

std::vector<Action> decode_offline(const CompositeHmm& hmm, const Eigen::MatrixXd& features,
                                   Arithmetic arithmetic) {
  return arithmetic == Arithmetic::float64
             ? decode_with<double, FloatEmissionScores>(hmm, features)
             : decode_with<std::int32_t, FixedEmissionScores>(hmm, features);
}

WorkflowLabels decode_sequence(const RecognitionModel& model,
                               const std::vector<ZoneBox>& workspace_zones,
                               const std::vector<std::optional<cv::Vec3d>>& left_m,
                               const std::vector<std::optional<cv::Vec3d>>& right_m,
                               Arithmetic arithmetic) {
  const Eigen::MatrixXd x = model.normalisation.apply(
      workflow_features(model.features, workspace_zones, left_m, right_m));
  const auto observed = [&](HandSide hand) -> Eigen::MatrixXd {
    return x.middleRows(model.features.observed_offset(hand),
                        model.features.observed_dimension(hand));
  };
  return {decode_offline(model.left, observed(HandSide::left), arithmetic),
          decode_offline(model.right, observed(HandSide::right), arithmetic)};
}

class OnlineWorkflowDecoder::HandEngine {
 public:
  HandEngine(const CompositeHmm& hmm, int lag, Arithmetic arithmetic) : hmm_(hmm) {
    if (arithmetic == Arithmetic::float64) {
      kernel_ = std::make_unique<FloatKernel>(hmm, lag);
    } else {
      kernel_ = std::make_unique<FixedKernel>(hmm, lag);
    }
  }

  void push(const Eigen::Ref<const Eigen::VectorXd>& x, OnlineDecoding& out) {
    const auto d = std::visit([&](auto& k) { return k->push(x); }, kernel_);
    if (d) emit(*d, out);
  }

  void finish(OnlineDecoding& out) {
    const auto rest = std::visit([](auto& k) { return k->decoder.finish(); }, kernel_);
    for (const LagDecision& d : rest) emit(d, out);
    if (current_) out.steps.push_back({*current_, current_start_, next_frame_});
    current_.reset();
    next_frame_ = 0;
  }

 private:
  void emit(const LagDecision& d, OnlineDecoding& out) {
    const Action action = hmm_.actions[d.action].action;
    const long long frame = next_frame_++;
    out.frames.push_back({frame, action, 1.0 / (1.0 + std::exp(-d.margin_nats))});
    if (current_ && *current_ != action) out.steps.push_back({*current_, current_start_, frame});
    if (!current_ || *current_ != action) {
      current_ = action;
      current_start_ = frame;
    }
  }

  const CompositeHmm& hmm_;
  std::variant<std::unique_ptr<FloatKernel>, std::unique_ptr<FixedKernel>> kernel_;
  std::optional<Action> current_;
  long long current_start_ = 0;
  long long next_frame_ = 0;
};

OnlineWorkflowDecoder::OnlineWorkflowDecoder(const RecognitionModel& model,
                                             const std::vector<ZoneBox>& workspace_zones,
                                             const OnlineDecoderOptions& options)
    : model_(model), features_(model.features, workspace_zones) {
  const int budget =
      static_cast<int>(std::floor(options.max_latency_s * model.features.fps + 1e-9));
  lag_frames_ = std::max(0, budget - model.features.lookahead_frames());
  for (const HandSide side : kBothHands) {
    engines_[side == HandSide::left ? 0 : 1] =
        std::make_unique<HandEngine>(model.hmm(side), lag_frames_, options.arithmetic);
  }
}

OnlineWorkflowDecoder::~OnlineWorkflowDecoder() = default;

int OnlineWorkflowDecoder::latency_frames() const {
  return model_.features.lookahead_frames() + lag_frames_;
}

void OnlineWorkflowDecoder::decode(const std::vector<FeatureVector>& features,
                                   OnlineWorkflowOutput& out) {
  const FeatureNormalisation& n = model_.normalisation;
  for (const FeatureVector& f : features) {
    normalised_ = ((f - n.mean).array() / n.scale.array()).matrix();
    for (const HandSide side : kBothHands) {
      const int hand = side == HandSide::left ? 0 : 1;
      engines_[hand]->push(normalised_.segment(model_.features.observed_offset(side),
                                               model_.features.observed_dimension(side)),
                           side == HandSide::left ? out.left : out.right);
    }
  }
}

void OnlineWorkflowDecoder::push(const std::optional<cv::Vec3d>& left_m,
                                 const std::optional<cv::Vec3d>& right_m,
                                 OnlineWorkflowOutput& out) {
  pending_.clear();
  features_.push(left_m, right_m, pending_);
  decode(pending_, out);
}

void OnlineWorkflowDecoder::finish(OnlineWorkflowOutput& out) {
  pending_.clear();
  features_.finish(pending_);
  decode(pending_, out);
  engines_[0]->finish(out.left);
  engines_[1]->finish(out.right);
}

}  // namespace handgrid::recognition
