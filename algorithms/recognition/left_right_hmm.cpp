#include "algorithms/recognition/left_right_hmm.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace handgrid::recognition {

namespace {
constexpr double kMinusInf = -std::numeric_limits<double>::infinity();
double safe_log(double p) { return p > 0 ? std::log(p) : kMinusInf; }
}  // namespace

double log_sum_exp(double a, double b) {
  if (a == kMinusInf) return b;
  if (b == kMinusInf) return a;
  return a > b ? a + std::log1p(std::exp(b - a)) : b + std::log1p(std::exp(a - b));
}

double LeftRightHmm::log_exit(int i) const {
  const int n = size();
  const GaussianState& s = states[i];
  if (i == n - 1) return safe_log(s.next + s.leave);
  if (i == n - 2) return safe_log(s.skip + s.leave);
  return safe_log(s.leave);
}

int LeftRightHmm::minimum_length() const {
  for (int i = 0; i < size(); ++i) {
    if (log_exit(i) > kMinusInf) return (i + 1) / 2 + 1;
  }
  return (size() + 1) / 2;
}

double log_gaussian(const Eigen::VectorXd& mean, const Eigen::VectorXd& variance,
                    const Eigen::VectorXd& x) {
  const double quadratic = ((x - mean).array().square() / variance.array()).sum();
  const double log_det = variance.array().log().sum();
  return -0.5 *
         (quadratic + log_det + static_cast<double>(x.size()) * std::log(2.0 * std::numbers::pi));
}

void set_mixture(GaussianState& state, std::vector<GaussianComponent> components) {
  if (components.size() == 1) {
    state.mean = std::move(components[0].mean);
    state.variance = std::move(components[0].variance);
    state.mixture.clear();
    return;
  }
  const Eigen::Index d = components.front().mean.size();
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(d), second_moment = Eigen::VectorXd::Zero(d);
  for (const GaussianComponent& c : components) {
    mean += c.weight * c.mean;
    second_moment += c.weight * (c.variance.array() + c.mean.array().square()).matrix();
  }
  state.mean = mean;
  state.variance = second_moment - mean.array().square().matrix();
  state.mixture = std::move(components);
}

double LeftRightHmm::log_component_emission(int i, int c, const Eigen::VectorXd& x) const {
  const GaussianState& s = states[i];
  return log_gaussian(s.component_mean(c), s.component_variance(c), x);
}

double LeftRightHmm::log_emission(int i, const Eigen::VectorXd& x) const {
  const GaussianState& s = states[i];
  if (s.mixture.empty()) return log_gaussian(s.mean, s.variance, x);
  double total = kMinusInf;
  for (const GaussianComponent& c : s.mixture) {
    total = log_sum_exp(total, safe_log(c.weight) + log_gaussian(c.mean, c.variance, x));
  }
  return total;
}

double LeftRightHmm::log_likelihood(const Eigen::MatrixXd& observations) const {
  const int n = size();
  const Eigen::Index frames = observations.cols();
  if (frames == 0 || n == 0) return kMinusInf;
  std::vector<double> alpha(n, kMinusInf), next_alpha(n);
  alpha[0] = log_emission(0, observations.col(0));
  for (Eigen::Index t = 1; t < frames; ++t) {
    for (int j = 0; j < n; ++j) {
      double a = alpha[j] + safe_log(states[j].stay);
      if (j >= 1) a = log_sum_exp(a, alpha[j - 1] + safe_log(states[j - 1].next));
      if (j >= 2) a = log_sum_exp(a, alpha[j - 2] + safe_log(states[j - 2].skip));
      next_alpha[j] = a == kMinusInf ? kMinusInf : a + log_emission(j, observations.col(t));
    }
    alpha.swap(next_alpha);
  }
  double total = kMinusInf;
  for (int i = 0; i < n; ++i) total = log_sum_exp(total, alpha[i] + log_exit(i));
  return total;
}

}  // namespace handgrid::recognition
