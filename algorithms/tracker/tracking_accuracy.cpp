// Running sums of tracking errors, summarised on demand.
#include "algorithms/tracker/tracking_accuracy.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::tracker {

TrackingAccuracyAccumulator::TrackingAccuracyAccumulator(const GridSpec& volume,
                                                         double inner_margin_m)
    : inner_(volume) {
  inner_.origin_m += cv::Vec3d::all(inner_margin_m);
  inner_.size_m -= cv::Vec3d::all(2.0 * inner_margin_m);
}

bool TrackingAccuracyAccumulator::in_volume(const std::optional<cv::Vec3d>& truth_m) const {
  return truth_m && inner_.contains(*truth_m);
}

void TrackingAccuracyAccumulator::add_hand(ErrorSums& sums, const std::optional<cv::Vec3d>& truth_m,
                                           const std::optional<cv::Vec3d>& estimate_m) {
  if (!in_volume(truth_m)) return;
  ++sums.in_volume;
  if (!estimate_m) return;
  ++sums.valid;
  const cv::Vec3d error = *estimate_m - *truth_m;
  sums.sum += error;
  sums.sum_sq += error.mul(error);
  sums.sum_3d_sq += error.dot(error);
  sums.max = std::max(sums.max, cv::norm(error));
}

void TrackingAccuracyAccumulator::add(const HandPairSample& s) {
  add_hand(left_, s.left_truth_m, s.left_estimate_m);
  add_hand(right_, s.right_truth_m, s.right_estimate_m);
  if (!(s.left_truth_m && s.right_truth_m && s.left_estimate_m && s.right_estimate_m)) return;
  const double straight = cv::norm(*s.left_estimate_m - *s.left_truth_m) +
                          cv::norm(*s.right_estimate_m - *s.right_truth_m);
  const double crossed = cv::norm(*s.left_estimate_m - *s.right_truth_m) +
                         cv::norm(*s.right_estimate_m - *s.left_truth_m);
  const bool now_crossed = crossed < straight;
  if (now_crossed) ++swapped_frames_;
  if (now_crossed && !crossed_) ++swaps_;
  crossed_ = now_crossed;
}

HandAccuracy TrackingAccuracyAccumulator::summary(const ErrorSums& sums) {
  HandAccuracy out;
  out.frames_in_volume = sums.in_volume;
  out.frames_valid = sums.valid;
  if (sums.valid == 0) return out;
  const double n = sums.valid;
  out.mean_error_m = sums.sum / n;
  for (int axis = 0; axis < 3; ++axis) {
    const double variance = sums.sum_sq[axis] / n - out.mean_error_m[axis] * out.mean_error_m[axis];
    out.error_std_m[axis] = std::sqrt(std::max(0.0, variance));
  }
  out.rmse_3d_m = std::sqrt(sums.sum_3d_sq / n);
  out.max_error_m = sums.max;
  return out;
}

TrackingAccuracy TrackingAccuracyAccumulator::result() const {
  return {summary(left_), summary(right_), swapped_frames_, swaps_};
}

}  // namespace handgrid::tracker
