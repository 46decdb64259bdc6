// Sub-cell hand position: the occupancy likelihood of the hand cube evaluated on a fine local
// lattice around a coarse estimate, instead of only at the 5 cm cell centres.
#pragma once

#include "algorithms/geometry/camera_model.hpp"
#include "algorithms/tracker/grid_spec.hpp"
#include "algorithms/tracker/screen_rectangles.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace handgrid::tracker {

// Two passes: a coarse lattice finds the plateau where the cube fits, a fine one around its centre
// gives the estimate.
struct SubCellRefinementConfig {
  double search_radius_m = 0.06;  // half-width of the coarse lattice cube around the start point
  double search_step_m = 0.02;
  double fine_radius_m = 0.015;
  double fine_step_m = 0.005;
  // Each pass takes the likelihood-weighted mean of its lattice points within this fraction of
  // its best one: the plateau where the cube model fits the hand.
  double plateau_fraction = 0.9;
  // With the shoulder known, the most distal coarse point (farthest from the shoulder) within
  // distal_fraction of the best fit marks the end of the arm's skin, and only points less than
  // distal_window_m nearer the shoulder than it are eligible.
  double distal_fraction = 0.75;
  double distal_window_m = 0.06;
  // Points are searched inside the volume of interest grown by this margin, never below its
  // floor (the desk top).
  double volume_margin_m = 0.03;
  // With the shoulder known, the estimate moves distal_edge_weight of the way along the arm
  // (horizontally, away from the shoulder) to where the skin ends less distal_edge_to_palm_m:
  // the first point, scanning away from the shoulder in distal_edge_step_m steps up to
  // distal_edge_reach_m, whose fit falls below distal_edge_fraction of the fine pass's best. The
  // plateau centre along a hand moves with what the cube takes behind the palm (a bare forearm,
  // or a sleeve that cuts the wrist off); the fingertips' edge does not, but moves forward by a
  // finger length when the hand opens. Their errors differ, so the blend beats either.
  double distal_edge_weight = 0.65;
  double distal_edge_fraction = 0.3;
  double distal_edge_to_palm_m = 0.075;
  double distal_edge_step_m = 0.005;
  double distal_edge_reach_m = 0.16;
};

struct RefinedHand {
  cv::Vec3d position_m{};
  float likelihood = 0.f;  // best lattice likelihood; 0 when nothing fits and position is coarse
};

class SubCellRefinement {
 public:
  SubCellRefinement(const RigCalibration& rig, const GridSpec& grid, int scale_level,
                    int min_cameras_seeing, const SubCellRefinementConfig& config = {});

  // Likelihood (product of skin fractions, as OccupancyLikelihood) of a hand cube centred at
  // `centre_m`, from the cameras' CV_32S mask integral images at the scale level.
  float likelihood_at(const cv::Vec3d& centre_m, const std::vector<cv::Mat>& mask_integrals) const;

  // Searches around `start_m` (a track's prediction, or the grid estimate of a new hand). With
  // `own_m` and `other_m` (this and the other hand's grid estimates) only points nearer to own_m
  // than to other_m are eligible: hands a few centimetres apart otherwise both settle on the
  // one that fits the cube better.
  RefinedHand refine(const cv::Vec3d& start_m, const std::vector<cv::Mat>& mask_integrals,
                     const std::optional<cv::Vec3d>& own_m = std::nullopt,
                     const std::optional<cv::Vec3d>& other_m = std::nullopt,
                     const std::optional<cv::Vec3d>& shoulder_m = std::nullopt,
                     const std::optional<cv::Vec3d>& other_hand_m = std::nullopt);

 private:
  int min_cameras_seeing_;
  SubCellRefinementConfig config_;
  // Distance from `from_m` along the unit vector `along` where the fit first drops below
  // `level`, interpolated between scan steps; nullopt when it stays above it within reach.
  std::optional<double> distal_edge_m(const cv::Vec3d& from_m, const cv::Vec3d& along, float level,
                                      const std::vector<cv::Mat>& mask_integrals) const;

  std::vector<cv::Vec3d> search_offsets_m_;  // lattice points relative to the lattice centre
  std::vector<cv::Vec3d> fine_offsets_m_;
  std::vector<HandCubeProjection> projections_;  // one per camera
  GridSpec reachable_;
  std::vector<float> search_likelihood_;  // per coarse lattice point, reused across calls
  std::vector<float> fine_likelihood_;    // per fine lattice point, reused across calls
};

}  // namespace handgrid::tracker
