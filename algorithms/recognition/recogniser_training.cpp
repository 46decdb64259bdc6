#include "algorithms/recognition/recogniser_training.hpp"

#include "algorithms/recognition/workflow_features.hpp"

#include <algorithm>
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
  // Per action, its segments with the index of the action before them (-1 at the start).
  std::vector<std::vector<Segment>> segments(n_actions);
  std::vector<std::vector<int>> previous(n_actions);
  for (std::size_t q = 0; q < features.size(); ++q) {
    const auto& l = labels[q];
    if (static_cast<Eigen::Index>(l.size()) != features[q].cols()) {
      throw std::invalid_argument("train_composite_hmm: one label per frame expected");
    }
    std::size_t begin = 0;
    int before = -1;
    for (std::size_t t = 1; t <= l.size(); ++t) {
      if (t < l.size() && l[t] == l[begin]) continue;
      const int a = grammar.index_of(l[begin]);
      if (a >= 0) {
        segments[a].push_back({static_cast<int>(q), static_cast<Eigen::Index>(begin),
                               static_cast<Eigen::Index>(t - begin)});
        previous[a].push_back(before);
        before = a;
      }
      begin = t;
    }
  }
  // The models: per action the general one, trained on all its segments, then its variants.
  struct Unit {
    int action;
    int after;  // -1 for the general model
  };
  std::vector<Unit> units;
  for (int a = 0; a < n_actions; ++a) {
    if (segments[a].empty()) {
      throw std::invalid_argument("train_composite_hmm: no labelled segment of '" +
                                  std::string(action_name(grammar.actions[a])) + "'");
    }
    units.push_back({a, -1});
    if (options.context_min_segments <= 0) continue;
    for (int p = 0; p < n_actions; ++p) {
      if (std::count(previous[a].begin(), previous[a].end(), p) >= options.context_min_segments) {
        units.push_back({a, p});
      }
    }
  }
  const auto unit_of = [&](int a, int p) {
    int general = -1;
    for (std::size_t u = 0; u < units.size(); ++u) {
      if (units[u].action != a) continue;
      if (units[u].after == p && p >= 0) return static_cast<int>(u);
      if (units[u].after < 0) general = static_cast<int>(u);
    }
    return general;
  };
  // Per sequence, the model index of each segment in order.
  std::vector<std::vector<int>> runs(features.size());
  {
    std::vector<std::size_t> next(n_actions, 0);
    std::vector<std::vector<std::pair<std::size_t, int>>> ordered(features.size());
    for (int a = 0; a < n_actions; ++a) {
      for (std::size_t k = 0; k < segments[a].size(); ++k) {
        const Segment& g = segments[a][k];
        ordered[g.sequence].push_back(
            {static_cast<std::size_t>(g.begin), unit_of(a, previous[a][k])});
      }
    }
    for (std::size_t q = 0; q < ordered.size(); ++q) {
      std::sort(ordered[q].begin(), ordered[q].end());
      for (const auto& [begin, u] : ordered[q]) runs[q].push_back(u);
    }
  }
  CompositeHmm model;
  const int total = static_cast<int>(units.size());
  for (int u = 0; u < total; ++u) {
    const int a = units[u].action;
    std::vector<Eigen::MatrixXd> data;
    for (std::size_t k = 0; k < segments[a].size(); ++k) {
      if (units[u].after >= 0 && previous[a][k] != units[u].after) continue;
      const Segment& g = segments[a][k];
      data.push_back(features[g.sequence].middleCols(g.begin, g.length));
    }
    std::vector<Eigen::Index> lengths;
    for (const Eigen::MatrixXd& d : data) lengths.push_back(d.cols());
    HmmTrainingOptions unit_options = options;
    unit_options.states = states_for_duration_floor(std::move(lengths), options);
    unit_options.early_exit =
        std::find(options.early_exit_actions.begin(), options.early_exit_actions.end(),
                  grammar.actions[a]) != options.early_exit_actions.end();
    const bool mixture_action =
        options.mixture_actions.empty() ||
        std::find(options.mixture_actions.begin(), options.mixture_actions.end(),
                  grammar.actions[a]) != options.mixture_actions.end();
    if (!mixture_action) unit_options.mixtures = 1;
    ActionHmm model_of_unit{grammar.actions[a], train_left_right_hmm(data, unit_options), {}};
    if (units[u].after >= 0) model_of_unit.after = grammar.actions[units[u].after];
    model.actions.push_back(std::move(model_of_unit));
    const bool action_done = u + 1 == total || units[u + 1].action != a;
    if (progress && action_done) progress(a + 1, n_actions);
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
  const auto observed = [&](HandSide hand) {
    std::vector<Eigen::MatrixXd> rows;
    for (const Eigen::MatrixXd& x : raw) {
      rows.push_back(
          x.middleRows(features.observed_offset(hand), features.observed_dimension(hand)));
    }
    return rows;
  };
  model.left = train_composite_hmm(grammar.left, observed(HandSide::left), left_labels, options,
                                   [&](int done, int) {
                                     if (progress) progress(done, total);
                                   });
  model.right = train_composite_hmm(grammar.right, observed(HandSide::right), right_labels, options,
                                    [&](int done, int) {
                                      if (progress) progress(left_count + done, total);
                                    });
  return model;
}

}  // namespace handgrid::recognition
