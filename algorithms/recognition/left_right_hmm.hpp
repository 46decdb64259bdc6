// A continuous left-to-right HMM for one action (paper IV): states in a chain, each with a
// diagonal Gaussian emission and three moves — stay, next, skip one. Moving past the last state
// leaves the model, which is how the composite HMM passes on to the next action; optionally a
// state may also leave the model directly (an early exit).
#pragma once

#include <Eigen/Core>

#include <vector>

namespace handgrid::recognition {

struct GaussianState {
  Eigen::VectorXd mean;
  Eigen::VectorXd variance;
  // Probabilities of moving by 0, 1 and 2 states; a move to index states() leaves the model and
  // one beyond it is impossible, so the last state has skip 0. They sum to 1.
  double stay = 0.0;
  double next = 0.0;
  double skip = 0.0;
  // Beyond the paper: probability of leaving the model straight from this state, besides the
  // chain's own exits (next from the last state, skip from the second last), so that a short
  // occurrence need not pass every other state (a hover of a few frames between two assembles
  // against an idle model that also holds the way back to rest). 0 unless trained with early
  // exits; stay + next + skip + leave = 1.
  double leave = 0.0;
};

struct LeftRightHmm {
  std::vector<GaussianState> states;

  int size() const { return static_cast<int>(states.size()); }
  int dimension() const { return states.empty() ? 0 : static_cast<int>(states[0].mean.size()); }
  // Log probability of leaving the model from state i (0 = impossible gives -inf).
  double log_exit(int i) const;
  // Log density of x under state i.
  double log_emission(int i, const Eigen::VectorXd& x) const;
  // Log likelihood that the model, entered at state 0, emits exactly the columns of
  // observations and then leaves (forward algorithm in log space).
  double log_likelihood(const Eigen::MatrixXd& observations) const;
  // Shortest segment the model can emit: every other state up to the first state it may leave
  // from, thanks to the skips.
  int minimum_length() const;
};

double log_sum_exp(double a, double b);

}  // namespace handgrid::recognition
