// Our forward log likelihood and Viterbi path against GHMM's (ghmm_cmodel_logp,
// ghmm_cmodel_viterbi) on the same flattened composite HMM and the same observations. Facts
// about GHMM this relies on: libghmm.so needs ATLAS's clapack_* symbols; for a multivariate
// model its Viterbi and its forward both take samples x dimension as the length, contrary to
// the Viterbi header; ghmm_cstate_alloc leaves a state's component count M at 0; its
// multivariate sampler does not reproduce the covariance it is given, so the observations are
// drawn here.
#include "algorithms/recognition/composite_forward.hpp"
#include "algorithms/recognition/emission_scores.hpp"
#include "algorithms/recognition/fixed_lag_decoder.hpp"
#include "tests/recognition/recognition_test_models.hpp"

#include <ghmm/ghmm.h>
#include <ghmm/sfoba.h>
#include <ghmm/smodel.h>
#include <ghmm/sviterbi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <utility>
#include <vector>

namespace {

using namespace handgrid;
using namespace handgrid::recognition;

// Three actions of two or three states in `dim` dimensions, means spread apart, variances
// varying per dimension, every move of the grammar possible; with `components` > 1 every state
// a mixture of that many diagonal Gaussians of uneven weights.
CompositeHmm peer_model(int dim, int components = 1) {
  CompositeHmm m;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> spread(-3.0, 3.0), var(0.3, 2.0), leave(0.1, 0.4);
  const Action actions[] = {Action::idle, Action::reach_bolt, Action::assemble};
  const int sizes[] = {2, 3, 3};
  for (int a = 0; a < 3; ++a) {
    ActionHmm ah{actions[a], {}, {}};
    for (int i = 0; i < sizes[a]; ++i) {
      GaussianState s;
      std::vector<GaussianComponent> mixture;
      double weights = 0.0;
      for (int c = 0; c < components; ++c) {
        GaussianComponent g{1.0 + c, Eigen::VectorXd(dim), Eigen::VectorXd(dim)};
        for (int k = 0; k < dim; ++k) {
          g.mean[k] = spread(rng);
          g.variance[k] = var(rng);
        }
        weights += g.weight;
        mixture.push_back(g);
      }
      for (GaussianComponent& g : mixture) g.weight /= weights;
      set_mixture(s, std::move(mixture));
      const double out = leave(rng);
      s.stay = 1.0 - out;
      const bool last = i + 1 == sizes[a];
      s.next = last ? out : 0.7 * out;
      s.skip = last ? 0.0 : 0.3 * out;
      ah.hmm.states.push_back(s);
    }
    m.actions.push_back(ah);
  }
  m.action_transition = Eigen::MatrixXd(3, 3);
  m.action_transition << 0.0, 0.6, 0.4,  //
      0.5, 0.0, 0.5,                     //
      0.7, 0.3, 0.0;
  m.initial = Eigen::Vector3d(0.5, 0.3, 0.2);
  return m;
}

// The composite as GHMM's plain transition matrix: inside an action stay, next, skip; leaving
// an action (next past its last state, or skip past it from the second last) goes to every
// other action's first state with the action transition probability.
Eigen::MatrixXd flat_transitions(const CompositeHmm& m, const Trellis<double>& t) {
  const int n = t.states();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int s = 0; s < n; ++s) {
    const int act = t.action_of[s];
    const auto& hmm = m.actions[act].hmm;
    const int local = s - t.first_state[act];
    const auto& st = hmm.states[local];
    a(s, s) = st.stay;
    if (local + 1 < hmm.size()) a(s, s + 1) = st.next;
    if (local + 2 < hmm.size()) a(s, s + 2) = st.skip;
    const double leave = std::exp(hmm.log_exit(local));
    for (int b = 0; b < t.actions(); ++b)
      a(s, t.first_state[b]) += leave * m.action_transition(act, b);
  }
  return a;
}

struct GhmmModel {
  ghmm_cmodel* model = nullptr;
  ~GhmmModel() {
    if (model) ghmm_cmodel_free(&model);
  }
};

void build_ghmm(const CompositeHmm& m, GhmmModel& out) {
  const Trellis<double> t = make_trellis<double>(m);
  const Eigen::MatrixXd a = flat_transitions(m, t);
  const int n = t.states();
  const int dim = m.dimension();
  const bool multivariate = dim > 1;
  ghmm_cmodel* g =
      ghmm_cmodel_calloc(n, GHMM_kContinuousHMM | (multivariate ? GHMM_kMultivariate : 0));
  ASSERT_NE(g, nullptr);
  out.model = g;
  g->M = 1;
  for (const ActionHmm& action : m.actions) {
    for (const GaussianState& state : action.hmm.states) g->M = std::max(g->M, state.components());
  }
  g->dim = dim;
  g->cos = 1;
  g->prior = -1;
  for (int s = 0; s < n; ++s) {
    int ins = 0, outs = 0;
    for (int r = 0; r < n; ++r) {
      ins += a(r, s) > 0;
      outs += a(s, r) > 0;
    }
    const int act = t.action_of[s];
    const GaussianState& gs = m.actions[act].hmm.states[s - t.first_state[act]];
    const int components = gs.components();
    ghmm_cstate* st = &g->s[s];
    ASSERT_EQ(ghmm_cstate_alloc(st, components, ins, outs, 1), 0);
    st->in_states = ins;
    st->out_states = outs;
    st->pi = s == t.first_state[act] ? m.initial[act] : 0.0;
    int k = 0;
    for (int r = 0; r < n; ++r) {
      if (a(s, r) > 0) {
        st->out_id[k] = r;
        st->out_a[0][k++] = a(s, r);
      }
    }
    k = 0;
    for (int r = 0; r < n; ++r) {
      if (a(r, s) > 0) {
        st->in_id[k] = r;
        st->in_a[0][k++] = a(r, s);
      }
    }
    st->M = components;  // ghmm_cstate_alloc leaves the per-state component count at 0
    for (int c = 0; c < components; ++c) {
      st->c[c] = gs.component_weight(c);
      const Eigen::VectorXd& mean = gs.component_mean(c);
      const Eigen::VectorXd& variance = gs.component_variance(c);
      ghmm_c_emission* e = &st->e[c];
      if (!multivariate) {
        e->type = normal;
        e->dimension = 1;
        e->mean.val = mean[0];
        e->variance.val = variance[0];
        continue;
      }
      e->type = multinormal;
      ASSERT_EQ(ghmm_c_emission_alloc(e, dim), 0);
      e->dimension = dim;
      double det = 1.0;
      for (int i = 0; i < dim; ++i) {
        e->mean.vec[i] = mean[i];
        for (int j = 0; j < dim; ++j) {
          const bool diag = i == j;
          e->variance.mat[i * dim + j] = diag ? variance[i] : 0.0;
          e->sigmainv[i * dim + j] = diag ? 1.0 / variance[i] : 0.0;
          e->sigmacd[i * dim + j] = diag ? std::sqrt(variance[i]) : 0.0;
        }
        det *= variance[i];
      }
      e->det = det;
    }
  }
}

// A path through the composite and its observations, drawn with our own generator.
std::vector<Eigen::VectorXd> sample(const CompositeHmm& m, int frames, std::uint64_t seed) {
  const Trellis<double> t = make_trellis<double>(m);
  const Eigen::MatrixXd a = flat_transitions(m, t);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> z(0.0, 1.0);
  auto draw = [&](const Eigen::VectorXd& p) {
    double r = u(rng) * p.sum();
    for (Eigen::Index i = 0; i < p.size(); ++i) {
      if ((r -= p[i]) <= 0) return static_cast<int>(i);
    }
    return static_cast<int>(p.size() - 1);
  };
  Eigen::VectorXd start = Eigen::VectorXd::Zero(t.states());
  for (int b = 0; b < t.actions(); ++b) start[t.first_state[b]] = m.initial[b];
  int s = draw(start);
  std::vector<Eigen::VectorXd> x;
  for (int f = 0; f < frames; ++f) {
    const int act = t.action_of[s];
    const GaussianState& gs = m.actions[act].hmm.states[s - t.first_state[act]];
    int c = 0;
    if (gs.components() > 1) {
      Eigen::VectorXd weights(gs.components());
      for (int k = 0; k < gs.components(); ++k) weights[k] = gs.component_weight(k);
      c = draw(weights);
    }
    const Eigen::VectorXd& mean = gs.component_mean(c);
    const Eigen::VectorXd& variance = gs.component_variance(c);
    Eigen::VectorXd o(mean.size());
    for (Eigen::Index k = 0; k < o.size(); ++k) o[k] = mean[k] + std::sqrt(variance[k]) * z(rng);
    x.push_back(o);
    s = draw(a.row(s).transpose());
  }
  return x;
}

void compare_with_ghmm(int dim, int frames, std::uint64_t seed, int components = 1) {
  const CompositeHmm m = peer_model(dim, components);
  GhmmModel g;
  build_ghmm(m, g);
  ASSERT_NE(g.model, nullptr);
  const auto x = sample(m, frames, seed);
  std::vector<double> flat;
  for (const auto& o : x) flat.insert(flat.end(), o.data(), o.data() + o.size());

  const Trellis<double> t = make_trellis<double>(m);
  const FloatEmissionScores e(m);
  std::vector<std::vector<double>> scores(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) e.compute(x[i], scores[i]);

  // For a multivariate model both calls take samples x dimension as the length.
  const int length = dim > 1 ? frames * dim : frames;
  double ghmm_log_p = 0.0;
  ASSERT_EQ(ghmm_cmodel_logp(g.model, flat.data(), length, &ghmm_log_p), 0);
  const double ours = forward_log_likelihood(t, scores);
  EXPECT_NEAR(ours, ghmm_log_p, 1e-6 * std::abs(ghmm_log_p));

  double viterbi_log_p = 0.0;
  int* path = ghmm_cmodel_viterbi(g.model, flat.data(), length, &viterbi_log_p);
  ASSERT_NE(path, nullptr);
  const std::vector<int> ghmm_path(path, path + frames);
  std::free(path);
  EXPECT_EQ(viterbi_states(t, scores), ghmm_path);
}

TEST(GhmmPeer, UnivariateForwardAndViterbi) { compare_with_ghmm(1, 300, 1); }

TEST(GhmmPeer, MultivariateDiagonalForwardAndViterbi) { compare_with_ghmm(4, 400, 2); }

TEST(GhmmPeer, LongSequenceStaysAccurate) { compare_with_ghmm(3, 3000, 3); }

TEST(GhmmPeer, UnivariateMixtureForwardAndViterbi) { compare_with_ghmm(1, 300, 4, 3); }

TEST(GhmmPeer, MultivariateDiagonalMixtureForwardAndViterbi) { compare_with_ghmm(4, 400, 5, 2); }

TEST(GhmmPeer, LongMixtureSequenceStaysAccurate) { compare_with_ghmm(3, 3000, 6, 3); }

}  // namespace
