// A hand's workflow model (paper IV, Fig. 5): one left-to-right HMM per action of its grammar,
// joined by action-to-action transitions the grammar allows.
#pragma once

#include "algorithms/core/action.hpp"
#include "algorithms/recognition/grammar.hpp"
#include "algorithms/recognition/left_right_hmm.hpp"

#include <Eigen/Core>

#include <vector>

namespace handgrid::recognition {

struct ActionHmm {
  Action action = Action::idle;
  LeftRightHmm hmm;
};

struct CompositeHmm {
  std::vector<ActionHmm> actions;  // in the grammar's order
  // [from][to]: probability that `to` follows when `from` ends; 0 where the grammar forbids it.
  Eigen::MatrixXd action_transition;
  Eigen::VectorXd initial;  // probability of each action at the first frame
  int dimension() const { return actions.empty() ? 0 : actions.front().hmm.dimension(); }
  int state_count() const;
};

// Transitions and initial probabilities estimated from the order of labelled segments, with one
// pseudo-count on every transition the grammar allows so that a pair never seen in training
// stays possible. runs holds, per training sequence, the index in actions of each labelled
// segment, in order.
void estimate_action_transitions(CompositeHmm& model, const HandGrammar& grammar,
                                 const std::vector<std::vector<int>>& runs);

}  // namespace handgrid::recognition
