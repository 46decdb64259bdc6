// Decoding both hands' actions: offline Viterbi over a whole sequence, and the online decoder the
// daemon runs, which takes both positions each frame and reports each frame's actions after a
// bounded latency, with a confidence, plus a step event whenever an action has ended.
#pragma once

#include "algorithms/recognition/fixed_lag_decoder.hpp"
#include "algorithms/recognition/recognition_model.hpp"
#include "algorithms/recognition/workflow_features.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace handgrid::recognition {

// Float is the reference; fixed point is what runs on the board.
enum class Arithmetic { float64, fixed_point };

// One action per column of normalised features.
std::vector<Action> decode_offline(const CompositeHmm& hmm, const Eigen::MatrixXd& features,
                                   Arithmetic arithmetic = Arithmetic::float64);

struct WorkflowLabels {
  std::vector<Action> left;
  std::vector<Action> right;
};

// Features, normalisation and offline Viterbi for both hands.
WorkflowLabels decode_sequence(const RecognitionModel& model,
                               const std::vector<ZoneBox>& workspace_zones,
                               const std::vector<std::optional<cv::Vec3d>>& left_m,
                               const std::vector<std::optional<cv::Vec3d>>& right_m,
                               Arithmetic arithmetic = Arithmetic::float64);

struct DecodedFrame {
  long long frame = 0;
  Action action = Action::idle;
  double confidence = 0.0;  // in (0.5, 1]: logistic of the decision margin
};

// A finished action: frames [start_frame, end_frame).
struct StepEvent {
  Action action = Action::idle;
  long long start_frame = 0;
  long long end_frame = 0;
};

struct OnlineDecoding {
  std::vector<DecodedFrame> frames;
  std::vector<StepEvent> steps;
};

struct OnlineWorkflowOutput {
  OnlineDecoding left;
  OnlineDecoding right;
  OnlineDecoding& hand(HandSide side) { return side == HandSide::left ? left : right; }
};

struct OnlineDecoderOptions {
  // From a position entering to its frame's actions leaving, features included.
  double max_latency_s = 0.3;
  Arithmetic arithmetic = Arithmetic::fixed_point;
};

class OnlineWorkflowDecoder {
 public:
  // workspace_zones: the run-time boxes, picked by the model's zone names. The model must
  // outlive the decoder.
  OnlineWorkflowDecoder(const RecognitionModel& model, const std::vector<ZoneBox>& workspace_zones,
                        const OnlineDecoderOptions& options = {});
  ~OnlineWorkflowDecoder();

  // Feature look-ahead plus decoder lag, never above max_latency_s (unless the features alone
  // need more).
  int latency_frames() const;
  // A position is empty when the tracker has no such hand this frame; appends what became final.
  void push(const std::optional<cv::Vec3d>& left_m, const std::optional<cv::Vec3d>& right_m,
            OnlineWorkflowOutput& out);
  // Flushes the frames still pending and ends both hands' last actions.
  void finish(OnlineWorkflowOutput& out);

 private:
  class HandEngine;
  void decode(const std::vector<FeatureVector>& features, OnlineWorkflowOutput& out);

  const RecognitionModel& model_;
  WorkflowFeatureStream features_;
  int lag_frames_ = 0;
  std::unique_ptr<HandEngine> engines_[2];
  std::vector<FeatureVector> pending_;
  FeatureVector normalised_;
};

}  // namespace handgrid::recognition
