// Trains the recogniser from labelled two-hand sequences: features, normalisation fitted on all
// frames, per hand one left-to-right HMM per action of its grammar from that action's labelled
// runs, and the action transitions from the order of the runs.
#pragma once

#include "algorithms/recognition/baum_welch.hpp"
#include "algorithms/recognition/recognition_model.hpp"

#include <opencv2/core.hpp>

#include <functional>
#include <optional>
#include <vector>

namespace handgrid::recognition {

struct LabelledSequence {
  std::vector<std::optional<cv::Vec3d>> left_m;  // at the definition's fps
  std::vector<std::optional<cv::Vec3d>> right_m;
  std::vector<Action> left_labels;  // one per frame
  std::vector<Action> right_labels;
};

// One hand's composite HMM from normalised features (columns are frames) and their labels.
// progress(done, total) is called after each action's HMMs, its variants included (may be
// empty).
CompositeHmm train_composite_hmm(const HandGrammar& grammar,
                                 const std::vector<Eigen::MatrixXd>& features,
                                 const std::vector<std::vector<Action>>& labels,
                                 const HmmTrainingOptions& options,
                                 const std::function<void(int done, int total)>& progress = {});

// progress counts action HMMs over both hands.
RecognitionModel train_recognition_model(
    const Grammar& grammar, const FeatureDefinition& features,
    const std::vector<ZoneBox>& workspace_zones, const std::vector<LabelledSequence>& sequences,
    const HmmTrainingOptions& options,
    const std::function<void(int done, int total)>& progress = {});

}  // namespace handgrid::recognition
