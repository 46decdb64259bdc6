#include "algorithms/recognition/baum_welch.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace handgrid::recognition {

namespace {

constexpr double kMinusInf = -std::numeric_limits<double>::infinity();

double safe_log(double p) { return p > 0 ? std::log(p) : kMinusInf; }

struct Accumulators {
  std::vector<double> occupancy;
  std::vector<Eigen::VectorXd> sum_x;
  std::vector<Eigen::VectorXd> sum_x2;
  std::vector<std::array<double, 4>> moves;  // stay, next, skip, leave

  Accumulators(int n, int d)
      : occupancy(n, 0.0),
        sum_x(n, Eigen::VectorXd::Zero(d)),
        sum_x2(n, Eigen::VectorXd::Zero(d)),
        moves(n, {0.0, 0.0, 0.0, 0.0}) {}
};

std::array<double, 3> log_moves(const GaussianState& s) {
  return {safe_log(s.stay), safe_log(s.next), safe_log(s.skip)};
}

// Log emission of every state at every frame, with each state's normaliser computed once.
Eigen::MatrixXd log_emissions(const LeftRightHmm& hmm, const Eigen::MatrixXd& x) {
  const int n = hmm.size();
  Eigen::MatrixXd log_b(n, x.cols());
  for (int i = 0; i < n; ++i) {
    const GaussianState& s = hmm.states[i];
    const Eigen::ArrayXd half_inverse = 0.5 / s.variance.array();
    const double normaliser = hmm.log_emission(i, s.mean);
    for (Eigen::Index t = 0; t < x.cols(); ++t) {
      log_b(i, t) = normaliser - ((x.col(t) - s.mean).array().square() * half_inverse).sum();
    }
  }
  return log_b;
}

// Forward-backward in log space; the slow but unconditionally safe path.
double accumulate_in_log_space(const LeftRightHmm& hmm, const Eigen::MatrixXd& x,
                               const Eigen::MatrixXd& log_b, Accumulators& acc) {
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
      acc.occupancy[i] += g;
      acc.sum_x[i] += g * x.col(t);
      acc.sum_x2[i] += g * x.col(t).array().square().matrix();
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
double accumulate_scaled(const LeftRightHmm& hmm, const Eigen::MatrixXd& x,
                         const Eigen::MatrixXd& log_b, Accumulators& acc) {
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
      acc.occupancy[i] += g;
      acc.sum_x[i] += g * x.col(t);
      acc.sum_x2[i] += g * x.col(t).array().square().matrix();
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
  const Eigen::MatrixXd log_b = log_emissions(hmm, x);
  // The scaled pass adds nothing before it knows it will not underflow.
  const double ll = accumulate_scaled(hmm, x, log_b, acc);
  if (std::isnan(ll)) return accumulate_in_log_space(hmm, x, log_b, acc);
  return ll;
}

void floor_variance(Eigen::VectorXd& variance, double floor) {
  variance = variance.cwiseMax(floor);
}

}  // namespace

LeftRightHmm segmental_initialisation(const std::vector<Eigen::MatrixXd>& segments,
                                      const HmmTrainingOptions& options) {
  if (segments.empty()) throw std::invalid_argument("segmental_initialisation: no segments");
  const int n = options.states;
  const Eigen::Index d = segments.front().rows();
  Accumulators acc(n, static_cast<int>(d));
  std::vector<double> entries(n, 0.0);
  for (const Eigen::MatrixXd& s : segments) {
    const Eigen::Index frames = s.cols();
    int previous = -1;
    for (Eigen::Index t = 0; t < frames; ++t) {
      const int i = static_cast<int>((t * n) / frames);
      acc.occupancy[i] += 1.0;
      acc.sum_x[i] += s.col(t);
      acc.sum_x2[i] += s.col(t).array().square().matrix();
      if (i != previous) entries[i] += 1.0;
      previous = i;
    }
  }
  double total_occupancy = 0;
  for (double o : acc.occupancy) total_occupancy += o;
  LeftRightHmm hmm;
  hmm.states.resize(n);
  for (int i = 0; i < n; ++i) {
    GaussianState& st = hmm.states[i];
    // States no segment reached borrow the pooled statistics of all frames.
    double occ = acc.occupancy[i];
    Eigen::VectorXd sx = acc.sum_x[i], sx2 = acc.sum_x2[i];
    if (occ < 1.0) {
      occ = total_occupancy;
      sx = Eigen::VectorXd::Zero(d);
      sx2 = Eigen::VectorXd::Zero(d);
      for (int k = 0; k < n; ++k) {
        sx += acc.sum_x[k];
        sx2 += acc.sum_x2[k];
      }
    }
    st.mean = sx / occ;
    st.variance = sx2 / occ - st.mean.array().square().matrix();
    floor_variance(st.variance, options.variance_floor);
    // Mean dwell of occupancy/entries frames gives the stay probability.
    const double dwell = std::max(1.0, acc.occupancy[i] / std::max(1.0, entries[i]));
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
  Accumulators acc(n, hmm.dimension());
  double total = 0.0;
  for (const Eigen::MatrixXd& s : segments) {
    const double ll = accumulate_segment(hmm, s, acc);
    if (std::isfinite(ll)) total += ll;
  }
  for (int i = 0; i < n; ++i) {
    GaussianState& st = hmm.states[i];
    if (acc.occupancy[i] > 1e-6) {
      st.mean = acc.sum_x[i] / acc.occupancy[i];
      st.variance = acc.sum_x2[i] / acc.occupancy[i] - st.mean.array().square().matrix();
      floor_variance(st.variance, variance_floor);
    }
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
