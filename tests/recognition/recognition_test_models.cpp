#include "tests/recognition/recognition_test_models.hpp"

namespace handgrid::recognition::test_models {

GaussianState state_1d(double mean, double variance, double stay, double next, double skip) {
  GaussianState s;
  s.mean = Eigen::VectorXd::Constant(1, mean);
  s.variance = Eigen::VectorXd::Constant(1, variance);
  s.stay = stay;
  s.next = next;
  s.skip = skip;
  return s;
}

Grammar tower_grammar() {
  Grammar g;
  g.right.actions = {Action::idle,         Action::reach_cube, Action::grasp_cube,
                     Action::retract_cube, Action::reach_bolt, Action::grasp_bolt,
                     Action::retract_bolt, Action::assemble};
  g.right.ordered_chains = {{Action::reach_cube, Action::grasp_cube, Action::retract_cube},
                            {Action::reach_bolt, Action::grasp_bolt, Action::retract_bolt}};
  g.left.actions = {Action::idle, Action::reach_bolt, Action::grasp_bolt, Action::retract_bolt,
                    Action::assemble};
  g.left.ordered_chains = {{Action::reach_bolt, Action::grasp_bolt, Action::retract_bolt}};
  return g;
}

CompositeHmm two_action_model() {
  CompositeHmm m;
  ActionHmm idle{Action::idle, {}, {}};
  idle.hmm.states = {state_1d(0.0, 1.0, 0.9, 0.1, 0.0)};
  ActionHmm assemble{Action::assemble, {}, {}};
  assemble.hmm.states = {state_1d(4.0, 1.0, 0.9, 0.1, 0.0)};
  m.actions = {idle, assemble};
  m.action_transition = Eigen::MatrixXd(2, 2);
  m.action_transition << 0.0, 1.0, 1.0, 0.0;
  m.initial = Eigen::VectorXd(2);
  m.initial << 0.5, 0.5;
  return m;
}

}  // namespace handgrid::recognition::test_models
