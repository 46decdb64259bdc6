// Per-frame pipeline of the float reference tracker.
#include "algorithms/tracker/hand_tracker.hpp"

#include "algorithms/tracker/scale_space.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace handgrid::tracker {
namespace {

HandEstimate estimate_of(const HandTrack& track) {
  HandEstimate out;
  if (!track.confirmed()) return out;
  out.valid = true;
  out.position_m = track.position_m();
  out.velocity_m_s = track.velocity_m_s();
  out.confidence = track.confidence();
  return out;
}

std::optional<cv::Vec3d> measured(const HandObservation& observation) {
  if (!observation.present) return std::nullopt;
  return observation.position_m;
}

}  // namespace

HandTracker::HandTracker(const RigCalibration& rig, const TrackerConfig& config, SkinModel skin)
    : rig_(rig),
      config_(config),
      skin_(std::move(skin)),
      rectangles_(ScreenRectangles::build(rig, config.grid, config.scale_level)),
      occupancy_(config.min_cameras_seeing),
      candidates_(config.grid, config.split),
      refinement_(rig, config.grid, config.scale_level, config.min_cameras_seeing,
                  config.refinement),
      left_(config.grid, config.track),
      right_(config.grid, config.track),
      scaled_(rig.cameras.size()),
      hsv_(rig.cameras.size()),
      masks_(rig.cameras.size()) {
  if (rig.cameras.empty()) throw std::invalid_argument("hand tracker: the rig has no cameras");
  likelihood_.reserve(static_cast<std::size_t>(config.grid.cell_count()));
}

void HandTracker::refine(HandObservation& hand, const std::optional<cv::Vec3d>& prediction_m) {
  if (!hand.present) return;
  const RefinedHand refined =
      refinement_.refine(prediction_m.value_or(hand.position_m), occupancy_.mask_integrals());
  if (refined.likelihood <= config_.cell_prior) return;
  hand.position_m = refined.position_m;
  hand.peak_likelihood = refined.likelihood;
}

TrackedHands HandTracker::update(const std::vector<cv::Mat>& bgr_images, std::int64_t t_us) {
  if (bgr_images.size() != rig_.cameras.size()) {
    throw std::invalid_argument("hand tracker: got " + std::to_string(bgr_images.size()) +
                                " images for " + std::to_string(rig_.cameras.size()) + " cameras");
  }
  const cv::Size calibrated(rig_.image_width, rig_.image_height);
  for (std::size_t c = 0; c < bgr_images.size(); ++c) {
    const cv::Mat& image = bgr_images[c];
    if (image.type() != CV_8UC3 || image.size() != calibrated) {
      throw std::invalid_argument("hand tracker: image of camera " + std::to_string(c) +
                                  " is not a " + std::to_string(calibrated.width) + "x" +
                                  std::to_string(calibrated.height) + " BGR image");
    }
    downsample(image, config_.scale_level, scaled_[c]);
    cv::cvtColor(scaled_[c], hsv_[c], cv::COLOR_BGR2HSV);
    skin_.skin_mask_hsv(hsv_[c], config_.skin_threshold, masks_[c]);
  }
  occupancy_.compute(rectangles_, masks_, likelihood_);

  const HandSeeds seeds{left_.predicted_position_m(t_us), right_.predicted_position_m(t_us)};
  observations_ = candidates_.split(likelihood_, config_.cell_prior, seeds);
  // A track's prediction is a better place to search than the grid estimate: where the hands'
  // views cross, two cameras also see skin at "ghost" points that no hand occupies.
  refine(observations_.left, seeds.left_m);
  refine(observations_.right, seeds.right_m);
  left_.step(t_us, measured(observations_.left), observations_.left.peak_likelihood);
  right_.step(t_us, measured(observations_.right), observations_.right.peak_likelihood);
  return {estimate_of(left_), estimate_of(right_)};
}

}  // namespace handgrid::tracker
