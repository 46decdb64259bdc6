#include "algorithms/recognition/composite_hmm.hpp"

namespace handgrid::recognition {

int CompositeHmm::state_count() const {
  int n = 0;
  for (const ActionHmm& a : actions) n += a.hmm.size();
  return n;
}

void estimate_action_transitions(CompositeHmm& model, const HandGrammar& grammar,
                                 const std::vector<std::vector<int>>& runs) {
  const int n = static_cast<int>(model.actions.size());
  Eigen::MatrixXd counts = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd first = Eigen::VectorXd::Ones(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (grammar.allows(model.actions[i].action, model.actions[j].action)) counts(i, j) = 1.0;
    }
  }
  for (const auto& r : runs) {
    if (r.empty()) continue;
    first[r.front()] += 1.0;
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
