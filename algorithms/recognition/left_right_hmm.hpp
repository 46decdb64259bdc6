// A continuous left-to-right HMM for one action (paper IV): states in a chain, each with a
// diagonal Gaussian emission (or, beyond the paper, a mixture of them) and three moves — stay,
// next, skip one. Moving past the last state leaves the model, which is how the composite HMM
// passes on to the next action; optionally a state may also leave the model directly (an early
// exit).
#pragma once

#include <Eigen/Core>

#include <vector>

namespace handgrid::recognition {

// One component of a state's Gaussian mixture.
struct GaussianComponent {
  double weight = 1.0;
  Eigen::VectorXd mean;
  Eigen::VectorXd variance;
};

struct GaussianState {
  Eigen::VectorXd mean;
  Eigen::VectorXd variance;
  // Beyond the paper (issue 5): when not empty, the state emits from this mixture of diagonal
  // Gaussians (weights summing to 1), and mean and variance are the mixture's overall moments,
  // which is what a reader of one Gaussian per state sees. Empty: the one Gaussian above.
  std::vector<GaussianComponent> mixture;
  int components() const { return mixture.empty() ? 1 : static_cast<int>(mixture.size()); }
  double component_weight(int c) const { return mixture.empty() ? 1.0 : mixture[c].weight; }
  const Eigen::VectorXd& component_mean(int c) const {
    return mixture.empty() ? mean : mixture[c].mean;
  }
  const Eigen::VectorXd& component_variance(int c) const {
    return mixture.empty() ? variance : mixture[c].variance;
  }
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
  // Log density of x under component c of state i, its weight left out.
  double log_component_emission(int i, int c, const Eigen::VectorXd& x) const;
  double log_likelihood(const Eigen::MatrixXd& observations) const;
  // Shortest segment the model can emit: every other state up to the first state it may leave
  // from, thanks to the skips.
  int minimum_length() const;
};

double log_sum_exp(double a, double b);

// Makes the state emit from these components (one or more), with its mean and variance set to
// their overall moments; a single component is stored as the plain Gaussian.
void set_mixture(GaussianState& state, std::vector<GaussianComponent> components);

// Log density of x under a diagonal Gaussian.
double log_gaussian(const Eigen::VectorXd& mean, const Eigen::VectorXd& variance,
                    const Eigen::VectorXd& x);

}  // namespace handgrid::recognition
