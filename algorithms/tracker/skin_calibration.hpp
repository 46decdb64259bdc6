// Learning the skin histogram from labelled frames: hue-saturation counts inside the regions
// where the hands are against counts from the rest of the frame, so that colours the desk and
// walls also show are rejected even when they appear between the fingers.
#pragma once

#include "algorithms/geometry/camera_model.hpp"
#include "algorithms/tracker/skin_model.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace handgrid::tracker {

struct SkinCalibrationConfig {
  int hue_bins = SkinModel::kDefaultHueBins;
  int saturation_bins = SkinModel::kDefaultSaturationBins;
  // A hand region holds the hand and whatever shows between and around the fingers; a colour is
  // skin to the extent its density in the hand regions exceeds this many times its density in
  // the background. A hand fills well under half of its region, so a colour the region shows
  // only as often as the background does is not skin; 4 was the best of 1, 2, 4 on simulated
  // recordings of seeds 5 and 77 (docs/skin-model.md).
  double background_weight = 4.0;
  // Bins with fewer hand-region pixels than this are noise (a few odd pixels per frame).
  double min_hand_pixels = 20.0;
  // Counts are spread over neighbouring bins (hue wraps) so that colours the calibration frames
  // just missed, under slightly different light, still count: 1 = a 3x3 box.
  int smoothing_radius_bins = 1;
};

// Pixels a hand may cover: the disc a sphere of `radius_m` around each palm centre projects to
// (bounding the projected sphere's silhouette), 255 inside, 0 elsewhere; palms behind the camera
// are skipped.
cv::Mat hand_region_mask(const CameraCalibration& camera, cv::Size image_px,
                         const std::vector<cv::Vec3d>& palms_m, double radius_m);

class SkinHistogramLearner {
 public:
  explicit SkinHistogramLearner(const SkinCalibrationConfig& config = {});

  // One CV_8UC3 BGR frame; `hand_region` (CV_8UC1, 255 = a hand may be there) selects the skin
  // sample, `background` (CV_8UC1, 255 = no skin there) the background sample. Pixels in
  // neither (the margin around a hand, a forearm) are not counted.
  void add(const cv::Mat& bgr, const cv::Mat& hand_region, const cv::Mat& background);

  double hand_pixels() const { return hand_total_; }
  double background_pixels() const { return background_total_; }
  // The learned P(skin | hue, saturation). Throws std::runtime_error when no hand pixel or no
  // background pixel has been added.
  SkinModel model() const;

 private:
  std::vector<double> smoothed(const std::vector<double>& counts) const;

  SkinCalibrationConfig config_;
  std::vector<double> hand_counts_, background_counts_;
  double hand_total_ = 0.0, background_total_ = 0.0;
};

// Intersection over union of binary masks (non-zero = set), accumulated over frames.
class MaskOverlap {
 public:
  void add(const cv::Mat& mask, const cv::Mat& reference);
  // 1 when both were always empty.
  double iou() const;
  std::int64_t intersection_px() const { return intersection_; }
  std::int64_t union_px() const { return union_; }

 private:
  std::int64_t intersection_ = 0, union_ = 0;
};

}  // namespace handgrid::tracker
