// Skin histogram learning from hand regions against the background, and mask overlap.
#include "algorithms/tracker/skin_calibration.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace handgrid::tracker {

cv::Mat hand_region_mask(const CameraCalibration& camera, cv::Size image_px,
                         const std::vector<cv::Vec3d>& palms_m, double radius_m) {
  cv::Mat mask(image_px, CV_8U, cv::Scalar(0));
  for (const cv::Vec3d& palm : palms_m) {
    const double depth_m = to_camera(camera, palm)[2];
    if (depth_m <= radius_m) continue;
    const cv::Point2d centre = project(camera, palm);
    // The silhouette of a sphere seen from distance d subtends asin(r / d); its tangent bounds
    // the disc (distortion aside, which is small near the hands).
    const double focal_px = std::max(camera.K(0, 0), camera.K(1, 1));
    const double radius_px =
        focal_px * radius_m / std::sqrt(depth_m * depth_m - radius_m * radius_m);
    cv::circle(mask, cv::Point(cvRound(centre.x), cvRound(centre.y)),
               std::max(1, static_cast<int>(std::ceil(radius_px))), cv::Scalar(255), cv::FILLED);
  }
  return mask;
}

SkinHistogramLearner::SkinHistogramLearner(const SkinCalibrationConfig& config) : config_(config) {
  // The model's own check of the binning, before any count is indexed by it.
  SkinModel::default_model(config.hue_bins, config.saturation_bins);
  hand_counts_.assign(static_cast<std::size_t>(config.hue_bins) * config.saturation_bins, 0.0);
  background_counts_.assign(hand_counts_.size(), 0.0);
  if (!(config.background_weight >= 0.0) || !(config.min_hand_pixels >= 0.0) ||
      config.smoothing_radius_bins < 0) {
    throw std::invalid_argument(
        "skin calibration: background weight, minimum pixels and smoothing must not be negative");
  }
}

void SkinHistogramLearner::add(const cv::Mat& bgr, const cv::Mat& hand_region,
                               const cv::Mat& background) {
  if (bgr.type() != CV_8UC3 || hand_region.type() != CV_8UC1 || background.type() != CV_8UC1 ||
      hand_region.size() != bgr.size() || background.size() != bgr.size()) {
    throw std::invalid_argument(
        "skin calibration: need a CV_8UC3 frame with CV_8UC1 hand and background masks of its "
        "size");
  }
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  const int s_bins = config_.saturation_bins;
  for (int y = 0; y < hsv.rows; ++y) {
    const cv::Vec3b* row = hsv.ptr<cv::Vec3b>(y);
    const std::uint8_t* hand = hand_region.ptr<std::uint8_t>(y);
    const std::uint8_t* rest = background.ptr<std::uint8_t>(y);
    for (int x = 0; x < hsv.cols; ++x) {
      if (!hand[x] && !rest[x]) continue;
      if (row[x][2] < SkinModel::kMinValue) continue;  // never skin at look-up either
      const int h = std::min<int>(row[x][0], 179);
      const std::size_t bin =
          static_cast<std::size_t>(h * config_.hue_bins / 180) * s_bins + row[x][1] * s_bins / 256;
      if (hand[x]) {
        hand_counts_[bin] += 1.0;
        hand_total_ += 1.0;
      } else {
        background_counts_[bin] += 1.0;
        background_total_ += 1.0;
      }
    }
  }
}

std::vector<double> SkinHistogramLearner::smoothed(const std::vector<double>& counts) const {
  const int h_bins = config_.hue_bins, s_bins = config_.saturation_bins;
  const int r = config_.smoothing_radius_bins;
  std::vector<double> out(counts.size(), 0.0);
  for (int hb = 0; hb < h_bins; ++hb) {
    for (int sb = 0; sb < s_bins; ++sb) {
      double sum = 0.0;
      for (int dh = -r; dh <= r; ++dh) {
        const int h = ((hb + dh) % h_bins + h_bins) % h_bins;  // hue is circular
        for (int ds = -r; ds <= r; ++ds) {
          const int s = sb + ds;
          if (s < 0 || s >= s_bins) continue;
          sum += counts[static_cast<std::size_t>(h) * s_bins + s];
        }
      }
      out[static_cast<std::size_t>(hb) * s_bins + sb] = sum;
    }
  }
  return out;
}

SkinModel SkinHistogramLearner::model() const {
  if (hand_total_ <= 0.0) {
    throw std::runtime_error("skin calibration: no pixel of a hand region was seen");
  }
  if (background_total_ <= 0.0) {
    throw std::runtime_error("skin calibration: no background pixel was seen");
  }
  const std::vector<double> hand = smoothed(hand_counts_);
  const std::vector<double> background = smoothed(background_counts_);
  std::vector<float> probability(hand.size(), 0.f);
  for (std::size_t bin = 0; bin < hand.size(); ++bin) {
    if (hand_counts_[bin] < config_.min_hand_pixels) continue;
    const double hand_density = hand[bin] / hand_total_;
    const double background_density = background[bin] / background_total_;
    const double unexplained = hand_density - config_.background_weight * background_density;
    probability[bin] = static_cast<float>(std::clamp(unexplained / hand_density, 0.0, 1.0));
  }
  return SkinModel(config_.hue_bins, config_.saturation_bins, std::move(probability));
}

void MaskOverlap::add(const cv::Mat& mask, const cv::Mat& reference) {
  CV_Assert(mask.type() == CV_8UC1 && reference.type() == CV_8UC1 &&
            mask.size() == reference.size());
  for (int y = 0; y < mask.rows; ++y) {
    const std::uint8_t* a = mask.ptr<std::uint8_t>(y);
    const std::uint8_t* b = reference.ptr<std::uint8_t>(y);
    for (int x = 0; x < mask.cols; ++x) {
      const bool in_a = a[x] != 0, in_b = b[x] != 0;
      intersection_ += in_a && in_b;
      union_ += in_a || in_b;
    }
  }
}

double MaskOverlap::iou() const {
  return union_ == 0 ? 1.0 : static_cast<double>(intersection_) / static_cast<double>(union_);
}

}  // namespace handgrid::tracker
