// Training of one action's left-to-right HMM from its labelled segments: segmental
// initialisation (each segment cut evenly among the states, and optionally each state's frames
// clustered by k-means into mixture components), then Baum-Welch in log space with a variance
// floor, until the log likelihood per frame stops improving.
#pragma once

#include "algorithms/core/action.hpp"
#include "algorithms/recognition/left_right_hmm.hpp"

#include <Eigen/Core>

#include <vector>

namespace handgrid::recognition {

struct HmmTrainingOptions {
  int states = 6;
  // In normalised feature units; keeps a state that saw a zone always off from turning the
  // zone into a hard constraint.
  double variance_floor = 0.2;
  int max_iterations = 25;
  // Stop when the log likelihood per frame improves by less than this (nats).
  double tolerance_per_frame = 1e-4;
  // Composite training: an action gets a variant model per predecessor action seen before at
  // least this many of its segments (composite_hmm.hpp); 0 trains one model per action.
  int context_min_segments = 0;
  // Beyond the paper: a floor on each action's duration, as a fraction of the action's
  // 10th-percentile segment length. An action HMM gets as many states (at least `states`, at
  // most max_states) as make its shortest path, every other state, that long; 0 keeps `states`
  // everywhere. A geometric dwell lets the decoder cut an action to a few frames when its
  // emissions look like the neighbours' (inserting a bolt against hovering at the tower); the
  // chain cannot.
  double duration_floor = 0.0;
  int max_states = 60;
  // Beyond the paper: this HMM's states may leave the model directly (GaussianState::leave),
  // each with a probability Baum-Welch learns, so that a short occurrence need not pass the
  // whole chain. Composite training sets it for the actions in early_exit_actions.
  bool early_exit = false;
  std::vector<Action> early_exit_actions;
  // Beyond the paper (issue 5): Gaussian components per state (1: one Gaussian, the paper's
  // model). Composite training gives this many to the actions in mixture_actions (all of them
  // when it is empty) and one to the others.
  int mixtures = 1;
  std::vector<Action> mixture_actions;
};

// States for an action HMM whose segments have these lengths (frames), by the duration floor.
int states_for_duration_floor(std::vector<Eigen::Index> segment_lengths,
                              const HmmTrainingOptions& options);

struct HmmTrainingReport {
  int iterations = 0;
  bool converged = false;
  double log_likelihood_per_frame = 0.0;
  int segments_used = 0;     // long enough for the model's shortest path
  int segments_skipped = 0;  // too short
};

// Each segment is one occurrence of the action, frames as columns.
LeftRightHmm segmental_initialisation(const std::vector<Eigen::MatrixXd>& segments,
                                      const HmmTrainingOptions& options);

// One re-estimation step; returns the total log likelihood before the update.
double baum_welch_step(LeftRightHmm& hmm, const std::vector<Eigen::MatrixXd>& segments,
                       double variance_floor);

LeftRightHmm train_left_right_hmm(const std::vector<Eigen::MatrixXd>& segments,
                                  const HmmTrainingOptions& options,
                                  HmmTrainingReport* report = nullptr);

}  // namespace handgrid::recognition
