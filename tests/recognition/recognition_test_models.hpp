// Small hand-made models and the tower grammar for the recogniser tests.
#pragma once

#include "algorithms/recognition/composite_hmm.hpp"
#include "algorithms/recognition/grammar.hpp"

namespace handgrid::recognition::test_models {

// One-dimensional state with the given moves.
GaussianState state_1d(double mean, double variance, double stay, double next, double skip);

// The grammar of models/tower-task.grammar.yaml, written out for tests that must not read files.
Grammar tower_grammar();

// Two actions (idle, assemble) of one state each in one dimension: idle emits around 0,
// assemble around 4, both with unit variance; each stays with 0.9 and then passes to the other.
CompositeHmm two_action_model();

}  // namespace handgrid::recognition::test_models
