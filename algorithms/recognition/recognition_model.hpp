// Everything needed to recognise both hands' actions: how the features are made and normalised,
// and each hand's composite HMM with the grammar it was built from. formats/model_file.hpp
// stores it.
#pragma once

#include "algorithms/recognition/composite_hmm.hpp"
#include "algorithms/recognition/feature_definition.hpp"
#include "algorithms/recognition/feature_normalisation.hpp"
#include "algorithms/recognition/grammar.hpp"
#include "algorithms/recognition/hand_side.hpp"

namespace handgrid::recognition {

struct RecognitionModel {
  Grammar grammar;
  FeatureDefinition features;
  FeatureNormalisation normalisation;
  CompositeHmm left;
  CompositeHmm right;

  const CompositeHmm& hmm(HandSide side) const { return side == HandSide::left ? left : right; }
  CompositeHmm& hmm(HandSide side) { return side == HandSide::left ? left : right; }
};

inline const HandGrammar& hand_grammar(const Grammar& g, HandSide side) {
  return side == HandSide::left ? g.left : g.right;
}

}  // namespace handgrid::recognition
