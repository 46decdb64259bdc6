// Which action may follow which, per hand (paper IV, Fig. 5): the actions of an ordered chain
// (reach, grasp, retract of a take) only in their order, and whole chains and free actions
// (assemble, idle) in any order. Read from a grammar file, never written into the decoder.
#pragma once

#include "algorithms/core/action.hpp"

#include <vector>

namespace handgrid::recognition {

struct HandGrammar {
  std::vector<Action> actions;                      // the hand's vocabulary, in model order
  std::vector<std::vector<Action>> ordered_chains;  // each member also in actions
  // May `to` begin right after `from` ends? (Never the same action: a run is one segment.)
  bool allows(Action from, Action to) const;
  bool knows(Action action) const;
  // Index in actions, or -1.
  int index_of(Action action) const;
};

struct Grammar {
  HandGrammar left;
  HandGrammar right;
};

}  // namespace handgrid::recognition
