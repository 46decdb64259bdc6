#include "algorithms/recognition/composite_forward.hpp"

#include "algorithms/recognition/left_right_hmm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace handgrid::recognition {

double forward_log_likelihood(const Trellis<double>& trellis,
                              const std::vector<std::vector<double>>& emissions) {
  constexpr double kMinusInf = -std::numeric_limits<double>::infinity();
  if (emissions.empty()) return kMinusInf;
  const int n = trellis.states();
  const int n_actions = trellis.actions();
  std::vector<double> alpha(n, kMinusInf), next(n), leave(n_actions);
  for (int a = 0; a < n_actions; ++a) {
    const int s = trellis.first_state[a];
    alpha[s] = trellis.initial[a] + emissions[0][s];
  }
  // The running total of the per-frame offsets keeps alpha near 0 over long sequences.
  double offset = 0.0;
  for (std::size_t t = 1; t < emissions.size(); ++t) {
    std::fill(leave.begin(), leave.end(), kMinusInf);
    for (int s = 0; s < n; ++s) {
      leave[trellis.action_of[s]] =
          log_sum_exp(leave[trellis.action_of[s]], alpha[s] + trellis.exit[s]);
    }
    for (int s = 0; s < n; ++s) {
      const int a = trellis.action_of[s];
      double v = alpha[s] + trellis.stay[s];
      if (s > trellis.first_state[a]) v = log_sum_exp(v, alpha[s - 1] + trellis.next[s - 1]);
      if (s > trellis.first_state[a] + 1) v = log_sum_exp(v, alpha[s - 2] + trellis.skip[s - 2]);
      if (s == trellis.first_state[a]) {
        for (int p = 0; p < n_actions; ++p) {
          v = log_sum_exp(v, leave[p] + trellis.transition[p * n_actions + a]);
        }
      }
      next[s] = v + emissions[t][s];
    }
    const double top = *std::max_element(next.begin(), next.end());
    if (top == kMinusInf) return kMinusInf;
    for (int s = 0; s < n; ++s) alpha[s] = next[s] - top;
    offset += top;
  }
  double total = kMinusInf;
  for (const double a : alpha) total = log_sum_exp(total, a);
  return total + offset;
}

}  // namespace handgrid::recognition
