#include "algorithms/recognition/baum_welch.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace handgrid::recognition {

namespace {

constexpr double kMinusInf = -std::numeric_limits<double>::infinity();

double safe_log(double p) { return p > 0 ? std::log(p) : kMinusInf; }

// Per state its emissions at every frame and, for a mixture state, each component's share of
// them (responsibility, components x frames; empty for a single Gaussian).
struct Emissions {
  Eigen::MatrixXd log_b;
  std::vector<Eigen::MatrixXd> responsibility;
};

struct ComponentStatistics {
  double occupancy = 0.0;
  Eigen::VectorXd sum_x;
  Eigen::VectorXd sum_x2;
};

void add_frame(ComponentStatistics& s, double g, const Eigen::VectorXd& x) {
  s.occupancy += g;
  s.sum_x += g * x;
  s.sum_x2 += g * x.array().square().matrix();
}

struct Accumulators {
  std::vector<std::vector<ComponentStatistics>> emission;  // per state, per component
  std::vector<std::array<double, 4>> moves;                // stay, next, skip, leave

  explicit Accumulators(const LeftRightHmm& hmm) : moves(hmm.size(), {0.0, 0.0, 0.0, 0.0}) {
    const Eigen::Index d = hmm.dimension();
    for (const GaussianState& s : hmm.states) {
      emission.emplace_back(s.components(), ComponentStatistics{0.0, Eigen::VectorXd::Zero(d),
                                                                Eigen::VectorXd::Zero(d)});
    }
  }

  // Frame t (x) spent in state i with probability g.
  void add(int i, Eigen::Index t, double g, const Eigen::VectorXd& x, const Emissions& e) {
    std::vector<ComponentStatistics>& components = emission[i];
    if (components.size() == 1) {
      add_frame(components[0], g, x);
      return;
    }
    for (std::size_t c = 0; c < components.size(); ++c) {
      const double r = g * e.responsibility[i](static_cast<Eigen::Index>(c), t);
      if (r > 0) add_frame(components[c], r, x);
    }
  }
};

std::array<double, 3> log_moves(const GaussianState& s) {
  return {safe_log(s.stay), safe_log(s.next), safe_log(s.skip)};
}

// Log emission of every state at every frame, with each Gaussian's normaliser computed once.
Emissions log_emissions(const LeftRightHmm& hmm, const Eigen::MatrixXd& x) {
  const int n = hmm.size();
  Emissions e;
  e.log_b.resize(n, x.cols());
  e.responsibility.resize(n);
  for (int i = 0; i < n; ++i) {
    const GaussianState& s = hmm.states[i];
    const int k = s.components();
    Eigen::MatrixXd log_component(k, x.cols());
    for (int c = 0; c < k; ++c) {
      const Eigen::VectorXd& mean = s.component_mean(c);
      const Eigen::ArrayXd half_inverse = 0.5 / s.component_variance(c).array();
      // A single Gaussian's weight is 1, whose log adds exactly nothing.
      const double normaliser =
          hmm.log_component_emission(i, c, mean) + safe_log(s.component_weight(c));
      for (Eigen::Index t = 0; t < x.cols(); ++t) {
        log_component(c, t) =
            normaliser - ((x.col(t) - mean).array().square() * half_inverse).sum();
      }
    }
    if (k == 1) {
      e.log_b.row(i) = log_component.row(0);
      continue;
    }
    e.responsibility[i].resize(k, x.cols());
    for (Eigen::Index t = 0; t < x.cols(); ++t) {
      const double top = log_component.col(t).maxCoeff();
      const Eigen::ArrayXd share = (log_component.col(t).array() - top).exp();
      const double sum = share.sum();
      e.log_b(i, t) = top + std::log(sum);
      e.responsibility[i].col(t) = (share / sum).matrix();
    }
  }
  return e;
}

// Forward-backward in log space; the slow but unconditionally safe path.
double accumulate_in_log_space(const LeftRightHmm& hmm, const Eigen::MatrixXd& x,
                               const Emissions& e, Accumulators& acc) {
  const Eigen::MatrixXd& log_b = e.log_b;
  const int n = hmm.size();
  const Eigen::Index frames = x.cols();
  std::vector<std::array<double, 3>> log_a(n);
  for (int i = 0; i < n; ++i) log_a[i] = log_moves(hmm.states[i]);

  Eigen::MatrixXd alpha = Eigen::MatrixXd::Constant(n, frames, kMinusInf);
  Eigen::MatrixXd beta = Eigen::MatrixXd::Constant(n, frames, kMinusInf);
  alpha(0, 0) = log_b(0, 0);
  for (Eigen::Index t = 1; t < frames; ++t) {
    for (int j = 0; j < n; ++j) {
      double a = kMinusInf;
      for (int d = 0; d < 3 && j - d >= 0; ++d)
        a = log_sum_exp(a, alpha(j - d, t - 1) + log_a[j - d][d]);
      alpha(j, t) = a == kMinusInf ? kMinusInf : a + log_b(j, t);
    }
  }
  for (int i = 0; i < n; ++i) beta(i, frames - 1) = hmm.log_exit(i);
  for (Eigen::Index t = frames - 2; t >= 0; --t) {
    for (int i = 0; i < n; ++i) {
      double b = kMinusInf;
      for (int d = 0; d < 3 && i + d < n; ++d) {
        b = log_sum_exp(b, log_a[i][d] + log_b(i + d, t + 1) + beta(i + d, t + 1));
      }
      beta(i, t) = b;
    }
  }
  const double ll = alpha(0, 0) + beta(0, 0);
  if (!std::isfinite(ll)) return ll;

  for (Eigen::Index t = 0; t < frames; ++t) {
    for (int i = 0; i < n; ++i) {
      const double g = std::exp(alpha(i, t) + beta(i, t) - ll);
      if (g <= 0) continue;
      acc.add(i, t, g, x.col(t), e);
    }
    for (int i = 0; i < n; ++i) {
      if (alpha(i, t) == kMinusInf) continue;
      for (int d = 0; d < 3; ++d) {
        if (t + 1 < frames) {
          if (i + d >= n) continue;
          acc.moves[i][d] +=
              std::exp(alpha(i, t) + log_a[i][d] + log_b(i + d, t + 1) + beta(i + d, t + 1) - ll);
        } else if (i + d == n) {
          acc.moves[i][d] += std::exp(alpha(i, t) + log_a[i][d] - ll);
        }
      }
      if (t + 1 == frames && hmm.states[i].leave > 0) {
        acc.moves[i][3] += std::exp(alpha(i, t) + std::log(hmm.states[i].leave) - ll);
      }
    }
  }
  return ll;
}

// Forward-backward with per-frame scaling (Rabiner): emissions relative to the frame's best
// state, forward variables normalised every frame. Returns NaN when a frame underflows (every
// reachable state hundreds of nats below the best one) or the backward pass overflows, for the
// caller to fall back to logs.
double accumulate_scaled(const LeftRightHmm& hmm, const Eigen::MatrixXd& x, const Emissions& e,
                         Accumulators& acc) {
  const Eigen::MatrixXd& log_b = e.log_b;
  const int n = hmm.size();
  const Eigen::Index frames = x.cols();
  Eigen::MatrixXd b(n, frames);
  double log_offset = 0.0;
  for (Eigen::Index t = 0; t < frames; ++t) {
    const double top = log_b.col(t).maxCoeff();
    log_offset += top;
    b.col(t) = (log_b.col(t).array() - top).exp().matrix();
  }
  std::vector<std::array<double, 3>> a(n);
  for (int i = 0; i < n; ++i) a[i] = {hmm.states[i].stay, hmm.states[i].next, hmm.states[i].skip};
  std::vector<double> exit(n, 0.0);
  for (int i = 0; i < n; ++i) exit[i] = std::exp(hmm.log_exit(i));

  Eigen::MatrixXd alpha = Eigen::MatrixXd::Zero(n, frames);
  Eigen::MatrixXd beta(n, frames);
  std::vector<double> scale(frames);
  alpha(0, 0) = b(0, 0);
  for (Eigen::Index t = 0; t < frames; ++t) {
    if (t > 0) {
      for (int j = 0; j < n; ++j) {
        double v = 0.0;
        for (int d = 0; d < 3 && j - d >= 0; ++d) v += alpha(j - d, t - 1) * a[j - d][d];
        alpha(j, t) = v * b(j, t);
      }
    }
    scale[t] = alpha.col(t).sum();
    if (!(scale[t] > 1e-300)) return std::numeric_limits<double>::quiet_NaN();
    alpha.col(t) /= scale[t];
  }
  double end = 0.0;
  for (int i = 0; i < n; ++i) end += alpha(i, frames - 1) * exit[i];
  if (!(end > 1e-300)) return std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < n; ++i) beta(i, frames - 1) = exit[i] / end;
  for (Eigen::Index t = frames - 2; t >= 0; --t) {
    for (int i = 0; i < n; ++i) {
      double v = 0.0;
      for (int d = 0; d < 3 && i + d < n; ++d) v += a[i][d] * b(i + d, t + 1) * beta(i + d, t + 1);
      beta(i, t) = v / scale[t + 1];
    }
  }
  // Tiny scales can still blow the backward variables up; the log-space pass handles those.
  if (!beta.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  double ll = log_offset + std::log(end);
  for (const double s : scale) ll += std::log(s);

  for (Eigen::Index t = 0; t < frames; ++t) {
    for (int i = 0; i < n; ++i) {
      const double g = alpha(i, t) * beta(i, t);
      if (g <= 0) continue;
      acc.add(i, t, g, x.col(t), e);
    }
    for (int i = 0; i < n; ++i) {
      if (alpha(i, t) == 0) continue;
      for (int d = 0; d < 3; ++d) {
        if (t + 1 < frames) {
          if (i + d < n) {
            acc.moves[i][d] +=
                alpha(i, t) * a[i][d] * b(i + d, t + 1) * beta(i + d, t + 1) / scale[t + 1];
          }
        } else if (i + d == n) {
          acc.moves[i][d] += alpha(i, t) * a[i][d] / end;
        }
      }
      if (t + 1 == frames) acc.moves[i][3] += alpha(i, t) * hmm.states[i].leave / end;
    }
  }
  return ll;
}

// Adds one segment's expected counts; returns its log likelihood.
double accumulate_segment(const LeftRightHmm& hmm, const Eigen::MatrixXd& x, Accumulators& acc) {
  const Emissions e = log_emissions(hmm, x);
  // The scaled pass adds nothing before it knows it will not underflow.
  const double ll = accumulate_scaled(hmm, x, e, acc);
  if (std::isnan(ll)) return accumulate_in_log_space(hmm, x, e, acc);
  return ll;
}

void floor_variance(Eigen::VectorXd& variance, double floor) {
  variance = variance.cwiseMax(floor);
}

// A component that loses its frames keeps this weight, so that its log weight stays within the
// fixed-point scores' range and a later iteration can still give it frames back.
constexpr double kMinimumComponentWeight = 1e-3;

// A state's frames (columns) split into at most k clusters by k-means, distances scaled by the
// state's variance, started from frames evenly spaced along its widest dimension; the clusters
// as weighted Gaussians with floored variances. Clusters left without a frame are dropped.
std::vector<GaussianComponent> kmeans_components(const Eigen::MatrixXd& frames, int k,
                                                 const Eigen::VectorXd& variance,
                                                 double variance_floor) {
  const Eigen::Index n = frames.cols();
  Eigen::Index widest = 0;
  variance.maxCoeff(&widest);
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return frames(widest, a) < frames(widest, b);
  });
  Eigen::MatrixXd centres(frames.rows(), k);
  for (int c = 0; c < k; ++c) {
    centres.col(c) = frames.col(order[static_cast<std::size_t>((2 * c + 1) * n / (2 * k))]);
  }
  const Eigen::ArrayXd inverse_variance = 1.0 / variance.array();
  std::vector<int> cluster(static_cast<std::size_t>(n), -1);
  constexpr int kMaxIterations = 50;
  for (int it = 0; it < kMaxIterations; ++it) {
    bool changed = false;
    for (Eigen::Index j = 0; j < n; ++j) {
      int best = 0;
      double best_distance = std::numeric_limits<double>::infinity();
      for (int c = 0; c < k; ++c) {
        const double distance =
            ((frames.col(j) - centres.col(c)).array().square() * inverse_variance).sum();
        if (distance < best_distance) {
          best_distance = distance;
          best = c;
        }
      }
      changed |= cluster[static_cast<std::size_t>(j)] != best;
      cluster[static_cast<std::size_t>(j)] = best;
    }
    if (!changed) break;
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(frames.rows(), k);
    std::vector<int> counts(static_cast<std::size_t>(k), 0);
    for (Eigen::Index j = 0; j < n; ++j) {
      sums.col(cluster[static_cast<std::size_t>(j)]) += frames.col(j);
      ++counts[static_cast<std::size_t>(cluster[static_cast<std::size_t>(j)])];
    }
    for (int c = 0; c < k; ++c) {
      if (counts[static_cast<std::size_t>(c)] > 0) {
        centres.col(c) = sums.col(c) / counts[static_cast<std::size_t>(c)];
      }
    }
  }
  std::vector<ComponentStatistics> stats(
      static_cast<std::size_t>(k),
      {0.0, Eigen::VectorXd::Zero(frames.rows()), Eigen::VectorXd::Zero(frames.rows())});
  for (Eigen::Index j = 0; j < n; ++j) {
    add_frame(stats[static_cast<std::size_t>(cluster[static_cast<std::size_t>(j)])], 1.0,
              frames.col(j));
  }
  std::vector<GaussianComponent> components;
  for (const ComponentStatistics& c : stats) {
    if (c.occupancy < 1.0) continue;
    GaussianComponent g;
    g.weight = c.occupancy / static_cast<double>(n);
    g.mean = c.sum_x / c.occupancy;
    g.variance = c.sum_x2 / c.occupancy - g.mean.array().square().matrix();
    floor_variance(g.variance, variance_floor);
    components.push_back(std::move(g));
  }
  return components;
}

// The M step of a state's emission from its expected counts.
void reestimate_emission(GaussianState& st, const std::vector<ComponentStatistics>& stats,
                         double variance_floor) {
  if (stats.size() == 1) {
    const ComponentStatistics& s = stats[0];
    if (s.occupancy > 1e-6) {
      st.mean = s.sum_x / s.occupancy;
      st.variance = s.sum_x2 / s.occupancy - st.mean.array().square().matrix();
      floor_variance(st.variance, variance_floor);
    }
    return;
  }
  double total = 0.0;
  for (const ComponentStatistics& s : stats) total += s.occupancy;
  if (total <= 1e-6) return;
  std::vector<GaussianComponent> components = st.mixture;
  double weights = 0.0;
  for (std::size_t c = 0; c < stats.size(); ++c) {
    const ComponentStatistics& s = stats[c];
    GaussianComponent& g = components[c];
    if (s.occupancy > 1e-6) {
      g.mean = s.sum_x / s.occupancy;
      g.variance = s.sum_x2 / s.occupancy - g.mean.array().square().matrix();
      floor_variance(g.variance, variance_floor);
    }
    g.weight = std::max(s.occupancy / total, kMinimumComponentWeight);
    weights += g.weight;
  }
  for (GaussianComponent& g : components) g.weight /= weights;
  set_mixture(st, std::move(components));
}

}  // namespace

LeftRightHmm segmental_initialisation(const std::vector<Eigen::MatrixXd>& segments,
                                      const HmmTrainingOptions& options) {
  if (segments.empty()) throw std::invalid_argument("segmental_initialisation: no segments");
  const int n = options.states;
  const Eigen::Index d = segments.front().rows();
  std::vector<ComponentStatistics> acc(static_cast<std::size_t>(n),
                                       {0.0, Eigen::VectorXd::Zero(d), Eigen::VectorXd::Zero(d)});
  std::vector<double> entries(n, 0.0);
  // Per state, its frames as (segment, column), for the mixture components' k-means.
  std::vector<std::vector<std::pair<std::size_t, Eigen::Index>>> members(
      options.mixtures > 1 ? static_cast<std::size_t>(n) : 0);
  for (std::size_t q = 0; q < segments.size(); ++q) {
    const Eigen::MatrixXd& s = segments[q];
    const Eigen::Index frames = s.cols();
    int previous = -1;
    for (Eigen::Index t = 0; t < frames; ++t) {
      const int i = static_cast<int>((t * n) / frames);
      add_frame(acc[i], 1.0, s.col(t));
      if (!members.empty()) members[i].emplace_back(q, t);
      if (i != previous) entries[i] += 1.0;
      previous = i;
    }
  }
  double total_occupancy = 0;
  for (const ComponentStatistics& a : acc) total_occupancy += a.occupancy;
  LeftRightHmm hmm;
  hmm.states.resize(n);
  for (int i = 0; i < n; ++i) {
    GaussianState& st = hmm.states[i];
    // States no segment reached borrow the pooled statistics of all frames.
    double occ = acc[i].occupancy;
    Eigen::VectorXd sx = acc[i].sum_x, sx2 = acc[i].sum_x2;
    if (occ < 1.0) {
      occ = total_occupancy;
      sx = Eigen::VectorXd::Zero(d);
      sx2 = Eigen::VectorXd::Zero(d);
      for (int k = 0; k < n; ++k) {
        sx += acc[k].sum_x;
        sx2 += acc[k].sum_x2;
      }
    }
    st.mean = sx / occ;
    st.variance = sx2 / occ - st.mean.array().square().matrix();
    floor_variance(st.variance, options.variance_floor);
    // Two frames at least per component, or the state keeps one Gaussian.
    if (!members.empty() && members[i].size() >= 2 * static_cast<std::size_t>(options.mixtures)) {
      Eigen::MatrixXd frames(d, static_cast<Eigen::Index>(members[i].size()));
      for (std::size_t j = 0; j < members[i].size(); ++j) {
        frames.col(static_cast<Eigen::Index>(j)) =
            segments[members[i][j].first].col(members[i][j].second);
      }
      set_mixture(st,
                  kmeans_components(frames, options.mixtures, st.variance, options.variance_floor));
    }
    // Mean dwell of occupancy/entries frames gives the stay probability.
    const double dwell = std::max(1.0, acc[i].occupancy / std::max(1.0, entries[i]));
    st.stay = 1.0 - 1.0 / dwell;
    const double out = 1.0 - st.stay;
    if (i == n - 1) {
      st.next = out;
      st.skip = 0.0;
    } else if (options.early_exit && i < n - 2) {
      // The last two states leave through next and skip already.
      st.next = 0.8 * out;
      st.skip = 0.1 * out;
      st.leave = 0.1 * out;
    } else {
      st.next = 0.9 * out;
      st.skip = 0.1 * out;
    }
    // Keep every move possible at the start so that Baum-Welch can still find it useful.
    if (st.stay < 0.05) {
      st.stay = 0.05;
      const double scale = 0.95 / (st.next + st.skip + st.leave);
      st.next *= scale;
      st.skip *= scale;
      st.leave *= scale;
    }
  }
  return hmm;
}

double baum_welch_step(LeftRightHmm& hmm, const std::vector<Eigen::MatrixXd>& segments,
                       double variance_floor) {
  const int n = hmm.size();
  Accumulators acc(hmm);
  double total = 0.0;
  for (const Eigen::MatrixXd& s : segments) {
    const double ll = accumulate_segment(hmm, s, acc);
    if (std::isfinite(ll)) total += ll;
  }
  for (int i = 0; i < n; ++i) {
    GaussianState& st = hmm.states[i];
    reestimate_emission(st, acc.emission[i], variance_floor);
    const auto& m = acc.moves[i];
    const double out = m[0] + m[1] + m[2] + m[3];
    if (out > 1e-9) {
      st.stay = m[0] / out;
      st.next = m[1] / out;
      st.skip = m[2] / out;
      st.leave = m[3] / out;
    }
  }
  return total;
}

int states_for_duration_floor(std::vector<Eigen::Index> segment_lengths,
                              const HmmTrainingOptions& options) {
  if (options.duration_floor <= 0.0 || segment_lengths.empty()) return options.states;
  const auto p10 =
      segment_lengths.begin() + static_cast<std::ptrdiff_t>(segment_lengths.size() / 10);
  std::nth_element(segment_lengths.begin(), p10, segment_lengths.end());
  const double floor_frames = options.duration_floor * static_cast<double>(*p10);
  // The shortest path visits (n + 1) / 2 states.
  const int n = 2 * static_cast<int>(std::floor(floor_frames)) - 1;
  return std::clamp(n, options.states, std::max(options.states, options.max_states));
}

LeftRightHmm train_left_right_hmm(const std::vector<Eigen::MatrixXd>& segments,
                                  const HmmTrainingOptions& options, HmmTrainingReport* report) {
  const int minimum = options.early_exit ? 1 : (options.states + 1) / 2;
  std::vector<Eigen::MatrixXd> usable;
  HmmTrainingReport r;
  double frames = 0;
  for (const Eigen::MatrixXd& s : segments) {
    if (s.cols() >= minimum) {
      usable.push_back(s);
      frames += static_cast<double>(s.cols());
    } else {
      ++r.segments_skipped;
    }
  }
  r.segments_used = static_cast<int>(usable.size());
  if (usable.empty()) throw std::invalid_argument("train_left_right_hmm: no usable segment");
  LeftRightHmm hmm = segmental_initialisation(usable, options);
  double previous = -std::numeric_limits<double>::infinity();
  for (int it = 0; it < options.max_iterations; ++it) {
    const double ll = baum_welch_step(hmm, usable, options.variance_floor) / frames;
    r.iterations = it + 1;
    r.log_likelihood_per_frame = ll;
    if (ll - previous < options.tolerance_per_frame) {
      r.converged = true;
      break;
    }
    previous = ll;
  }
  if (report) *report = r;
  return hmm;
}

}  // namespace handgrid::recognition
