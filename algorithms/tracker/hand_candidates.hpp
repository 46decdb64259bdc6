// From the cell likelihoods to at most two hand observations: candidate cells above a prior,
// split into left and right hand by a seeded two-cluster weighted k-means.
#pragma once

#include "algorithms/tracker/grid_spec.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace handgrid::tracker {

struct HandSplitConfig {
  // Candidate weight (sum of cell likelihoods) below which no hand is reported.
  double min_hand_mass = 0.3;
  // Two hands only when the lighter cluster carries at least this fraction of the heavier's mass.
  double second_hand_mass_fraction = 0.2;
  // Without two existing tracks, clusters closer than this are one hand split in halves.
  double min_hand_separation_m = 0.1;
  // Identities follow the seeds; they swap only when the swapped pairing is shorter by this much
  // in summed distance, so hands passing close keep their names.
  double identity_hysteresis_m = 0.05;
  // A hand's position is the weighted mean of its cluster's cells within this radius of the
  // cluster's peak cell; arms, other skin and the other hand's fringe stay out. 0 = whole cluster.
  double refine_radius_m = 0.075;
  // The peak is the most distal (largest y, away from the worker) cell among those within this
  // fraction of the cluster's maximum: a bare forearm forms a ridge of equally likely cells
  // pointing back at the worker, with the hand at its far end. 1 = plain maximum.
  double distal_peak_fraction = 0.8;
  // A lone hand takes the identity of the nearest seed within this distance, else goes by x.
  double seed_association_radius_m = 0.25;
  // One hand with nothing to follow is the left one when its x is below this (worker's midline).
  double worker_midline_x_m = 0.85;
  int max_iterations = 10;
};

struct HandObservation {
  bool present = false;
  cv::Vec3d position_m{};
  double mass = 0.0;            // summed likelihood of the cluster's cells
  float peak_likelihood = 0.f;  // likelihood of the peak cell
};

struct HandObservations {
  HandObservation left, right;
};

// Where each hand is expected (normally the tracks' predictions); nullopt when not tracked.
struct HandSeeds {
  std::optional<cv::Vec3d> left_m, right_m;
};

class HandCandidates {
 public:
  explicit HandCandidates(const GridSpec& grid, const HandSplitConfig& config = {});

  // `likelihood` has one value per grid cell; cells above `cell_prior` are candidates. With no
  // seeds the initial split is the paper's: candidates left and right of their weighted mean x.
  HandObservations split(const std::vector<float>& likelihood, float cell_prior,
                         const HandSeeds& seeds);

  // Candidates of the last split, for diagnostics.
  std::size_t candidate_count() const { return candidates_.size(); }

 private:
  struct Candidate {
    cv::Vec3d position_m;
    double weight;
    int level;  // likelihood quantised for comparisons
    int cluster;
  };

  void initial_centres(const HandSeeds& seeds, cv::Vec3d centres[2]) const;
  void run_two_means(cv::Vec3d centres[2], double masses[2]);
  HandObservation observe_cluster(int cluster) const;  // cluster -1 = all candidates

  HandSplitConfig config_;
  std::vector<cv::Vec3d> cell_centres_m_;
  std::vector<Candidate> candidates_;
};

}  // namespace handgrid::tracker
