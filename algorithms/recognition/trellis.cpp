#include "algorithms/recognition/trellis.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::recognition {

std::int32_t ScoreTraits<std::int32_t>::from_nats(double nats) {
  const double units = std::round(nats * kFixedUnitsPerNat);
  if (!(units > minus_infinity())) return minus_infinity();
  return units > 0 ? static_cast<std::int32_t>(std::min(units, 1e9))
                   : static_cast<std::int32_t>(units);
}

template <typename Score>
Trellis<Score> make_trellis(const CompositeHmm& model) {
  using Traits = ScoreTraits<Score>;
  auto score_of = [](double p) {
    return p > 0 ? Traits::from_nats(std::log(p)) : Traits::minus_infinity();
  };
  Trellis<Score> t;
  const int n_actions = static_cast<int>(model.actions.size());
  for (int a = 0; a < n_actions; ++a) {
    const LeftRightHmm& hmm = model.actions[a].hmm;
    t.first_state.push_back(t.states());
    t.label.push_back(static_cast<int>(model.actions[a].action));
    for (int i = 0; i < hmm.size(); ++i) {
      const GaussianState& s = hmm.states[i];
      t.action_of.push_back(a);
      t.stay.push_back(score_of(s.stay));
      t.next.push_back(i + 1 < hmm.size() ? score_of(s.next) : Traits::minus_infinity());
      t.skip.push_back(i + 2 < hmm.size() ? score_of(s.skip) : Traits::minus_infinity());
      const double exit_log = hmm.log_exit(i);
      t.exit.push_back(std::isfinite(exit_log) ? Traits::from_nats(exit_log)
                                               : Traits::minus_infinity());
    }
    t.initial.push_back(score_of(model.initial[a]));
  }
  for (int from = 0; from < n_actions; ++from) {
    for (int to = 0; to < n_actions; ++to) {
      t.transition.push_back(score_of(model.action_transition(from, to)));
    }
  }
  return t;
}

template Trellis<double> make_trellis<double>(const CompositeHmm&);
template Trellis<std::int32_t> make_trellis<std::int32_t>(const CompositeHmm&);

}  // namespace handgrid::recognition
