// Forward algorithm over a composite HMM's trellis: the log likelihood of a whole observation
// sequence, summed over every path the grammar allows, ending in any state. Used to score a
// model on data, and the quantity a peer library's forward computes on the flattened model.
#pragma once

#include "algorithms/recognition/trellis.hpp"

#include <vector>

namespace handgrid::recognition {

// emissions[t][s]: log emission of trellis state s at frame t.
double forward_log_likelihood(const Trellis<double>& trellis,
                              const std::vector<std::vector<double>>& emissions);

}  // namespace handgrid::recognition
