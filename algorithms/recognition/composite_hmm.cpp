#include "algorithms/recognition/composite_hmm.hpp"

namespace handgrid::recognition {

int CompositeHmm::state_count() const {
  int n = 0;
  for (const ActionHmm& a : actions) n += a.hmm.size();
  return n;
}

bool CompositeHmm::allows(const HandGrammar& grammar, int from, int to) const {
  const Action previous = actions[from].action;
  if (!grammar.allows(previous, actions[to].action)) return false;
  if (actions[to].after) return *actions[to].after == previous;
  for (const ActionHmm& variant : actions) {
    if (variant.action == actions[to].action && variant.after == previous) return false;
  }
  return true;
}

void estimate_action_transitions(CompositeHmm& model, const HandGrammar& grammar,
                                 const std::vector<std::vector<int>>& runs) {
  const int n = static_cast<int>(model.actions.size());
  Eigen::MatrixXd counts = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd first = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    if (model.may_start(i)) first[i] = 1.0;
    for (int j = 0; j < n; ++j) {
      if (model.allows(grammar, i, j)) counts(i, j) = 1.0;
    }
  }
  for (const auto& r : runs) {
    if (r.empty()) continue;
    if (first[r.front()] > 0) first[r.front()] += 1.0;
    for (std::size_t k = 1; k < r.size(); ++k) {
      if (counts(r[k - 1], r[k]) > 0) counts(r[k - 1], r[k]) += 1.0;
    }
  }
  model.action_transition = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const double row = counts.row(i).sum();
    if (row > 0) model.action_transition.row(i) = counts.row(i) / row;
  }
  model.initial = first / first.sum();
}

}  // namespace handgrid::recognition
