// Seeded weighted 2-means over the candidate cells and the per-hand position estimate.
#include "algorithms/tracker/hand_candidates.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace handgrid::tracker {
namespace {

double distance_m(const cv::Vec3d& a, const cv::Vec3d& b) { return cv::norm(a - b); }

// Likelihood in steps of 1/256, rounded: far coarser than the 2.5 / 65536 by which the integer
// path's cell likelihoods may differ from the float reference's.
int likelihood_level(float likelihood) {
  return static_cast<int>(std::lround(static_cast<double>(likelihood) * 256.0));
}

}  // namespace

HandCandidates::HandCandidates(const GridSpec& grid, const HandSplitConfig& config)
    : config_(config) {
  const int cells = grid.cell_count();
  cell_centres_m_.reserve(static_cast<std::size_t>(cells));
  for (int cell = 0; cell < cells; ++cell) cell_centres_m_.push_back(grid.cell_centre_m(cell));
  candidates_.reserve(static_cast<std::size_t>(cells));
}

void HandCandidates::initial_centres(const HandSeeds& seeds, cv::Vec3d centres[2]) const {
  if (seeds.left_m && seeds.right_m) {
    centres[0] = *seeds.left_m;
    centres[1] = *seeds.right_m;
    return;
  }
  if (seeds.left_m || seeds.right_m) {
    // The untracked hand starts at the strong candidate farthest from the tracked one.
    const cv::Vec3d tracked = seeds.left_m ? *seeds.left_m : *seeds.right_m;
    int max_level = 0;
    for (const Candidate& c : candidates_) max_level = std::max(max_level, c.level);
    cv::Vec3d farthest = tracked;
    double farthest_m = -1.0;
    for (const Candidate& c : candidates_) {
      if (2 * c.level < max_level) continue;
      const double d = distance_m(c.position_m, tracked);
      if (d > farthest_m) {
        farthest_m = d;
        farthest = c.position_m;
      }
    }
    centres[0] = seeds.left_m ? tracked : farthest;
    centres[1] = seeds.left_m ? farthest : tracked;
    return;
  }
  // The paper's split: weighted means of the candidates either side of their weighted mean x.
  double mass = 0.0, mean_x = 0.0;
  for (const Candidate& c : candidates_) {
    mass += c.weight;
    mean_x += c.weight * c.position_m[0];
  }
  mean_x /= mass;
  cv::Vec3d sums[2] = {{}, {}};
  double masses[2] = {0.0, 0.0};
  for (const Candidate& c : candidates_) {
    const int side = c.position_m[0] < mean_x ? 0 : 1;
    sums[side] += c.weight * c.position_m;
    masses[side] += c.weight;
  }
  for (int k = 0; k < 2; ++k) {
    centres[k] = masses[k] > 0.0 ? sums[k] / masses[k] : sums[1 - k] / masses[1 - k];
  }
}

void HandCandidates::run_two_means(cv::Vec3d centres[2], double masses[2]) {
  for (Candidate& c : candidates_) c.cluster = -1;
  for (int iteration = 0; iteration < config_.max_iterations; ++iteration) {
    bool changed = false;
    for (Candidate& c : candidates_) {
      const int nearest = cv::norm(c.position_m - centres[1], cv::NORM_L2SQR) <
                                  cv::norm(c.position_m - centres[0], cv::NORM_L2SQR)
                              ? 1
                              : 0;
      changed = changed || nearest != c.cluster;
      c.cluster = nearest;
    }
    cv::Vec3d sums[2] = {{}, {}};
    masses[0] = masses[1] = 0.0;
    for (const Candidate& c : candidates_) {
      sums[c.cluster] += c.weight * c.position_m;
      masses[c.cluster] += c.weight;
    }
    for (int k = 0; k < 2; ++k) {
      if (masses[k] > 0.0) centres[k] = sums[k] / masses[k];
    }
    if (!changed) break;
  }
}

HandObservation HandCandidates::observe_cluster(int cluster) const {
  auto member = [&](const Candidate& c) { return cluster < 0 || c.cluster == cluster; };
  int max_level = 0;
  for (const Candidate& c : candidates_) {
    if (member(c)) max_level = std::max(max_level, c.level);
  }
  // Decided on quantised levels, ties by cell order: the float and integer likelihoods differ in
  // the last bits, and must not pick different peaks.
  const Candidate* peak = nullptr;
  for (const Candidate& c : candidates_) {
    if (!member(c) || c.level < config_.distal_peak_fraction * max_level) continue;
    if (peak == nullptr || c.position_m[1] > peak->position_m[1] ||
        (c.position_m[1] == peak->position_m[1] && c.level > peak->level)) {
      peak = &c;
    }
  }
  HandObservation out;
  if (peak == nullptr) return out;
  cv::Vec3d sum{};
  double local_mass = 0.0;
  for (const Candidate& c : candidates_) {
    if (!member(c)) continue;
    out.mass += c.weight;
    if (config_.refine_radius_m > 0.0 &&
        distance_m(c.position_m, peak->position_m) > config_.refine_radius_m) {
      continue;
    }
    sum += c.weight * c.position_m;
    local_mass += c.weight;
  }
  out.present = true;
  out.position_m = sum / local_mass;
  out.peak_likelihood = static_cast<float>(peak->weight);
  return out;
}

HandObservations HandCandidates::split(const std::vector<float>& likelihood, float cell_prior,
                                       const HandSeeds& seeds) {
  if (likelihood.size() != cell_centres_m_.size()) {
    throw std::invalid_argument("hand candidates: likelihood size does not match the grid");
  }
  candidates_.clear();
  double total_mass = 0.0;
  const int prior_level = likelihood_level(cell_prior);
  for (std::size_t cell = 0; cell < likelihood.size(); ++cell) {
    const int level = likelihood_level(likelihood[cell]);
    if (level <= prior_level) continue;
    candidates_.push_back({cell_centres_m_[cell], likelihood[cell], level, -1});
    total_mass += likelihood[cell];
  }
  HandObservations out;
  if (total_mass < config_.min_hand_mass) return out;

  cv::Vec3d centres[2];
  double masses[2];
  initial_centres(seeds, centres);
  run_two_means(centres, masses);

  const bool both_tracked = seeds.left_m && seeds.right_m;
  const bool two_hands =
      std::min(masses[0], masses[1]) >=
          config_.second_hand_mass_fraction * std::max(masses[0], masses[1]) &&
      (both_tracked || distance_m(centres[0], centres[1]) >= config_.min_hand_separation_m);

  if (!two_hands) {
    const HandObservation hand = observe_cluster(-1);
    bool is_left = hand.position_m[0] < config_.worker_midline_x_m;
    const double to_left = seeds.left_m ? distance_m(hand.position_m, *seeds.left_m) : HUGE_VAL;
    const double to_right = seeds.right_m ? distance_m(hand.position_m, *seeds.right_m) : HUGE_VAL;
    if (std::min(to_left, to_right) <= config_.seed_association_radius_m) {
      is_left = to_left <= to_right;
    }
    (is_left ? out.left : out.right) = hand;
    return out;
  }

  // Cluster 0 grew from the left seed, cluster 1 from the right one.
  HandObservation first = observe_cluster(0);
  HandObservation second = observe_cluster(1);
  bool swap = false;
  if (both_tracked) {
    const double kept =
        distance_m(first.position_m, *seeds.left_m) + distance_m(second.position_m, *seeds.right_m);
    const double swapped =
        distance_m(first.position_m, *seeds.right_m) + distance_m(second.position_m, *seeds.left_m);
    swap = swapped < kept - config_.identity_hysteresis_m;
  } else if (seeds.left_m) {
    swap = distance_m(second.position_m, *seeds.left_m) <
           distance_m(first.position_m, *seeds.left_m) - config_.identity_hysteresis_m;
  } else if (seeds.right_m) {
    swap = distance_m(first.position_m, *seeds.right_m) <
           distance_m(second.position_m, *seeds.right_m) - config_.identity_hysteresis_m;
  } else {
    swap = first.position_m[0] > second.position_m[0];
  }
  if (swap) std::swap(first, second);
  out.left = first;
  out.right = second;
  return out;
}

}  // namespace handgrid::tracker
