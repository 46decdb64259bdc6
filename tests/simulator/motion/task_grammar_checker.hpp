// An independent reading of the tower task's grammar (paper IV, Fig. 5), written without the
// generator's plan code so that the two cannot share a mistake: it takes two label sequences
// and reports every way they break the task.
#pragma once

#include "algorithms/core/action.hpp"

#include <string>
#include <vector>

namespace handgrid::sim::testing {

struct GrammarReport {
  std::vector<std::string> violations;  // empty when the labels follow the grammar
  int towers = 0;                       // complete towers found
  std::vector<int> bolts_per_joint;     // over all towers, in order
};

// Per hand: takes run reach → grasp → retract in that order (each a run of frames), a retract is
// followed by assemble or idle; the left hand never has cube actions. Over both hands, ordered by
// the end of their retracts (arrival at the tower): each tower is six cube takes with 1–5 bolt
// takes before every cube after the first. The sequences must start and end idle and hold whole
// towers.
GrammarReport check_task_grammar(const std::vector<Action>& left, const std::vector<Action>& right,
                                 int cubes_per_tower = 6);

}  // namespace handgrid::sim::testing
