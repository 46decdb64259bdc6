#include "algorithms/recognition/recogniser_training.hpp"

#include "algorithms/recognition/workflow_features.hpp"

#include <stdexcept>
#include <string>

namespace handgrid::recognition {

namespace {

struct Segment {
  int sequence = 0;
  Eigen::Index begin = 0;
  Eigen::Index length = 0;
};

}  // namespace

CompositeHmm train_composite_hmm(const HandGrammar& grammar,
                                 const std::vector<Eigen::MatrixXd>& features,
                                 const std::vector<std::vector<Action>>& labels,
                                 const HmmTrainingOptions& options,
                                 const std::function<void(int done, int total)>& progress) {
  const int n_actions = static_cast<int>(grammar.actions.size());
  std::vector<std::vector<Segment>> segments(n_actions);
  // Per sequence, the action index of each segment in order.
  std::vector<std::vector<int>> runs(features.size());
  for (std::size_t q = 0; q < features.size(); ++q) {
    const auto& l = labels[q];
    if (static_cast<Eigen::Index>(l.size()) != features[q].cols()) {
      throw std::invalid_argument("train_composite_hmm: one label per frame expected");
    }
    std::size_t begin = 0;
    for (std::size_t t = 1; t <= l.size(); ++t) {
      if (t < l.size() && l[t] == l[begin]) continue;
      const int a = grammar.index_of(l[begin]);
      if (a >= 0) {
        runs[q].push_back(a);
        segments[a].push_back({static_cast<int>(q), static_cast<Eigen::Index>(begin),
                               static_cast<Eigen::Index>(t - begin)});
      }
      begin = t;
    }
  }
  CompositeHmm model;
  for (int a = 0; a < n_actions; ++a) {
    if (segments[a].empty()) {
      throw std::invalid_argument("train_composite_hmm: no labelled segment of '" +
                                  std::string(action_name(grammar.actions[a])) + "'");
    }
    std::vector<Eigen::MatrixXd> data;
    for (const Segment& g : segments[a]) {
      data.push_back(features[g.sequence].middleCols(g.begin, g.length));
    }
    model.actions.push_back({grammar.actions[a], train_left_right_hmm(data, options)});
    if (progress) progress(a + 1, n_actions);
  }
  estimate_action_transitions(model, grammar, runs);
  return model;
}

RecognitionModel train_recognition_model(const Grammar& grammar, const FeatureDefinition& features,
                                         const std::vector<ZoneBox>& workspace_zones,
                                         const std::vector<LabelledSequence>& sequences,
                                         const HmmTrainingOptions& options,
                                         const std::function<void(int done, int total)>& progress) {
  RecognitionModel model;
  model.grammar = grammar;
  model.features = features;
  std::vector<Eigen::MatrixXd> raw;
  std::vector<std::vector<Action>> left_labels, right_labels;
  for (const LabelledSequence& s : sequences) {
    if (s.left_m.empty()) continue;
    if (s.left_labels.size() != s.left_m.size() || s.right_labels.size() != s.right_m.size()) {
      throw std::invalid_argument("train_recognition_model: one label per position expected");
    }
    raw.push_back(workflow_features(features, workspace_zones, s.left_m, s.right_m));
    left_labels.push_back(s.left_labels);
    right_labels.push_back(s.right_labels);
  }
  model.normalisation = FeatureNormalisation::fit(raw);
  for (Eigen::MatrixXd& x : raw) x = model.normalisation.apply(x);
  const int total = static_cast<int>(grammar.left.actions.size() + grammar.right.actions.size());
  const int left_count = static_cast<int>(grammar.left.actions.size());
  model.left = train_composite_hmm(grammar.left, raw, left_labels, options, [&](int done, int) {
    if (progress) progress(done, total);
  });
  model.right = train_composite_hmm(grammar.right, raw, right_labels, options, [&](int done, int) {
    if (progress) progress(left_count + done, total);
  });
  return model;
}

}  // namespace handgrid::recognition
