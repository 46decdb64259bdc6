// The float reference hand tracker: per frame pair, skin segmentation in a scale space, the 3D
// occupancy grid, the left/right split and one Kalman track per hand (paper section III).
#pragma once

#include "algorithms/geometry/camera_model.hpp"
#include "algorithms/tracker/grid_spec.hpp"
#include "algorithms/tracker/hand_candidates.hpp"
#include "algorithms/tracker/hand_track.hpp"
#include "algorithms/tracker/occupancy_likelihood.hpp"
#include "algorithms/tracker/screen_rectangles.hpp"
#include "algorithms/tracker/skin_model.hpp"
#include "algorithms/tracker/sub_cell_refinement.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace handgrid::tracker {

struct TrackerConfig {
  GridSpec grid;
  int scale_level = 1;          // 640x480 frames are evaluated at 320x240
  float skin_threshold = 0.4f;  // skin probability at which a pixel counts as skin
  float cell_prior = 0.05f;     // cells at or below this likelihood are no hand candidates
  // Cells seen by fewer cameras get no likelihood; see OccupancyLikelihood.
  int min_cameras_seeing = 2;
  HandSplitConfig split;
  SubCellRefinementConfig refinement;
  HandTrackConfig track;
};

struct HandEstimate {
  bool valid = false;
  cv::Vec3d position_m{};
  cv::Vec3d velocity_m_s{};
  float confidence = 0.f;
};

struct TrackedHands {
  HandEstimate left, right;
};

class HandTracker {
 public:
  HandTracker(const RigCalibration& rig, const TrackerConfig& config, SkinModel skin);

  // One CV_8UC3 BGR image per camera, in calibration order, of the calibrated size; t_us is the
  // capture time (monotonic). Throws std::invalid_argument on a mismatching frame set.
  TrackedHands update(const std::vector<cv::Mat>& bgr_images, std::int64_t t_us);

  // Last frame's grid likelihoods (GridSpec cell order), for the console and annotations.
  const std::vector<float>& cell_likelihood() const { return likelihood_; }
  // Last frame's skin masks at the scale level, one per camera.
  const std::vector<cv::Mat>& skin_masks() const { return masks_; }
  // Last frame's hand observations (refined, before filtering).
  const HandObservations& observations() const { return observations_; }
  const ScreenRectangles& screen_rectangles() const { return rectangles_; }
  const TrackerConfig& config() const { return config_; }

 private:
  void refine(HandObservation& hand, const std::optional<cv::Vec3d>& prediction_m);

  RigCalibration rig_;
  TrackerConfig config_;
  SkinModel skin_;
  ScreenRectangles rectangles_;
  OccupancyLikelihood occupancy_;
  HandCandidates candidates_;
  SubCellRefinement refinement_;
  HandTrack left_, right_;

  std::vector<cv::Mat> scaled_, hsv_, masks_;
  std::vector<float> likelihood_;
  HandObservations observations_;
};

}  // namespace handgrid::tracker
