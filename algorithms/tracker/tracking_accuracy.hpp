// Accuracy of tracked hand positions against ground truth: per-axis error statistics, 3D RMSE,
// the share of frames a present hand is reported, and left/right identity swaps.
#pragma once

#include "algorithms/tracker/grid_spec.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace handgrid::tracker {

// One frame pair: where each hand truly is (nullopt = absent) and what the tracker reported
// (nullopt = not valid).
struct HandPairSample {
  std::optional<cv::Vec3d> left_truth_m, right_truth_m;
  std::optional<cv::Vec3d> left_estimate_m, right_estimate_m;
};

struct HandAccuracy {
  int frames_in_volume = 0;  // frames with the true hand inside the volume
  int frames_valid = 0;      // of those, frames the tracker reported the hand
  cv::Vec3d mean_error_m{};  // estimate - truth, per axis, over valid frames in the volume
  cv::Vec3d error_std_m{};
  double rmse_3d_m = 0.0;
  double max_error_m = 0.0;
  double valid_fraction() const {
    return frames_in_volume > 0 ? static_cast<double>(frames_valid) / frames_in_volume : 0.0;
  }
};

struct TrackingAccuracy {
  HandAccuracy left, right;
  // Frames with both hands present and reported where the crossed pairing (left estimate with
  // right truth and vice versa) is closer than the straight one.
  int swapped_frames = 0;
  // Times the pairing turned from straight to crossed.
  int swaps = 0;
};

class TrackingAccuracyAccumulator {
 public:
  // A true hand counts as in the volume when it is inside `volume` shrunk by `inner_margin_m`:
  // a hand at the very edge is only partly seen and its truth point may lie just outside.
  explicit TrackingAccuracyAccumulator(const GridSpec& volume, double inner_margin_m = 0.0);

  void add(const HandPairSample& sample);
  // Statistics of everything added so far; several recordings may feed one accumulator.
  TrackingAccuracy result() const;
  // Ends a recording: the next sample does not continue the previous one's swap state.
  void end_sequence() { crossed_ = false; }

 private:
  struct ErrorSums {
    int in_volume = 0;
    int valid = 0;
    cv::Vec3d sum{}, sum_sq{};
    double sum_3d_sq = 0.0;
    double max = 0.0;
  };
  bool in_volume(const std::optional<cv::Vec3d>& truth_m) const;
  void add_hand(ErrorSums& sums, const std::optional<cv::Vec3d>& truth_m,
                const std::optional<cv::Vec3d>& estimate_m);
  static HandAccuracy summary(const ErrorSums& sums);

  GridSpec inner_;
  ErrorSums left_, right_;
  int swapped_frames_ = 0;
  int swaps_ = 0;
  bool crossed_ = false;
};

}  // namespace handgrid::tracker
