// A hand's workflow model (paper IV, Fig. 5): one left-to-right HMM per action of its grammar,
// joined by action-to-action transitions the grammar allows.
#pragma once

#include "algorithms/core/action.hpp"
#include "algorithms/recognition/grammar.hpp"
#include "algorithms/recognition/left_right_hmm.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace handgrid::recognition {

struct ActionHmm {
  Action action = Action::idle;
  LeftRightHmm hmm;
  // Beyond the paper: a context-dependent variant is entered only right after `after` ends (as
  // a speech recogniser's context-dependent phone), so that e.g. placing a cube (assemble after
  // retract_cube) and steadying the tower (assemble after idle) get models of their own. A
  // variant-free model is entered from every other allowed predecessor and at the first frame.
  std::optional<Action> after;
};

struct CompositeHmm {
  std::vector<ActionHmm> actions;  // in the grammar's order
  // [from][to]: probability that `to` follows when `from` ends; 0 where the grammar forbids it.
  Eigen::MatrixXd action_transition;
  Eigen::VectorXd initial;  // probability of each action at the first frame
  int dimension() const { return actions.empty() ? 0 : actions.front().hmm.dimension(); }
  int state_count() const;
  // May model `to` begin right after model `from` ends: the grammar allows their actions, and
  // `to` is the variant for `from`'s action (or the general one when there is no such variant).
  bool allows(const HandGrammar& grammar, int from, int to) const;
  bool may_start(int model) const { return !actions[model].after.has_value(); }
};

// Transitions and initial probabilities estimated from the order of labelled segments, with one
// pseudo-count on every transition allows() permits so that a pair never seen in training
// stays possible. runs holds, per training sequence, the index in actions of each labelled
// segment, in order.
void estimate_action_transitions(CompositeHmm& model, const HandGrammar& grammar,
                                 const std::vector<std::vector<int>>& runs);

}  // namespace handgrid::recognition
