// Scoring decoded labels against the truth as the paper does (V): strict accuracy, and
// general-movement accuracy where any sub-action of a take counts for the take; plus the
// confusion matrix over the eight actions.
#pragma once

#include "algorithms/core/action.hpp"

#include <array>
#include <vector>

namespace handgrid::recognition {

struct RecognitionScores {
  // counts[truth][decoded], indexed by Action's value.
  std::array<std::array<long long, kAllActions.size()>, kAllActions.size()> counts{};

  void add(const std::vector<Action>& truth, const std::vector<Action>& decoded);
  void add(const RecognitionScores& other);
  long long frames() const;
  double strict_accuracy() const;
  double general_movement_accuracy() const;
};

}  // namespace handgrid::recognition
