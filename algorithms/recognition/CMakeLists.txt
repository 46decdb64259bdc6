# Assembly-step recognition (paper IV-V): features, left-to-right HMMs and Baum-Welch, composite
# HMMs from a grammar, offline Viterbi, fixed-lag online decoding in float and fixed point.
add_library(handgrid_recognition
  assembly_log.cpp
  baum_welch.cpp
  centred_filter.cpp
  composite_forward.cpp
  composite_hmm.cpp
  emission_scores.cpp
  feature_definition.cpp
  feature_normalisation.cpp
  fixed_lag_decoder.cpp
  gap_bridge.cpp
  grammar.cpp
  hand_features.cpp
  left_right_hmm.cpp
  recogniser_training.cpp
  recognition_scores.cpp
  resampling.cpp
  trellis.cpp
  viterbi_step.cpp
  workflow_decoding.cpp
  workflow_features.cpp
)
handgrid_target_defaults(handgrid_recognition)
# The emission scores' quadratic forms in NEON: every AArch64 core has it.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "aarch64|arm64")
  target_sources(handgrid_recognition PRIVATE emission_scores_neon.cpp)
endif()
target_link_libraries(handgrid_recognition PUBLIC handgrid_algorithms)
