// Per-frame pipeline of the float reference tracker.
#include "algorithms/tracker/hand_tracker.hpp"

#include "algorithms/tracker/integer_kernels.hpp"
#include "algorithms/tracker/scale_space.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace handgrid::tracker {
namespace {

std::optional<cv::Vec3d> measured(const HandObservation& observation) {
  if (!observation.present) return std::nullopt;
  return observation.position_m;
}

}  // namespace

HandTracker::HandTracker(const RigCalibration& rig, const TrackerConfig& config, SkinModel skin)
    : rig_(rig),
      config_(config),
      skin_(std::move(skin)),
      rectangles_(ScreenRectangles::build(rig, config_.grid, config_.scale_level)),
      occupancy_(config_.min_cameras_seeing),
      occupancy_q16_(config_.min_cameras_seeing),
      candidates_(config_.grid, config_.split),
      refinement_(rig, config_.grid, config_.scale_level, config_.min_cameras_seeing,
                  config_.refinement),
      one_camera_search_(rig, config_.grid.hand_cube_m, config_.scale_level, config_.one_camera),
      left_(config_.grid, config_.track),
      right_(config_.grid, config_.track),
      scaled_(rig.cameras.size()),
      hsv_(rig.cameras.size()),
      masks_(rig.cameras.size()),
      bgr_(rig.cameras.size()),
      frame_masks_(rig.cameras.size()),
      halvings_(rig.cameras.size(),
                std::vector<cv::Mat>(static_cast<std::size_t>(std::max(0, config_.scale_level)))) {
  if (rig.cameras.empty()) throw std::invalid_argument("hand tracker: the rig has no cameras");
  if (config_.fixed_point) {
    skin_lookup_.emplace(skin_, config_.skin_threshold);
    halved_skin_lookup_.emplace(*skin_lookup_);
  }
  likelihood_.reserve(static_cast<std::size_t>(config_.grid.cell_count()));
  likelihood_q16_.reserve(static_cast<std::size_t>(config_.grid.cell_count()));
}

void HandTracker::segment(const cv::Mat& image, ImageFormat format, int levels,
                          std::size_t camera) {
  // Native formats go straight to the mask in the integer path when one halving or none is
  // left; otherwise via BGR.
  if (format != ImageFormat::bgr && skin_lookup_ && levels == 0) {
    halved_skin_lookup_->mask_yuv(image, format, masks_[camera]);
    return;
  }
  if (format != ImageFormat::bgr && (!skin_lookup_ || levels != 1 || image.rows % 2 != 0)) {
    convert_to_bgr(image, format, bgr_[camera]);
    segment(bgr_[camera], ImageFormat::bgr, levels, camera);
    return;
  }
  if (!skin_lookup_) {
    downsample(image, levels, scaled_[camera]);
    cv::cvtColor(scaled_[camera], hsv_[camera], cv::COLOR_BGR2HSV);
    skin_.skin_mask_hsv(hsv_[camera], config_.skin_threshold, masks_[camera]);
    return;
  }
  // Integer halvings while the size is even (always for the calibrated 640x480 at the default
  // levels), the last one fused with the colour lookup; an odd size falls back to the area
  // resize, which gives the same pixels.
  const cv::Mat* level = &image;
  std::vector<cv::Mat>& halvings = halvings_[camera];
  const auto count = static_cast<std::size_t>(levels);
  for (std::size_t k = 0; k < count; ++k) {
    const cv::Size size = picture_size(*level, format);
    if (size.width % 2 != 0 || size.height % 2 != 0) {
      downsample(image, levels, halvings[count - 1]);
      level = &halvings[count - 1];
      break;
    }
    if (k + 1 == count) {
      halved_skin_lookup_->mask_half(*level, format, masks_[camera]);
      return;
    }
    halve_bgr(*level, halvings[k]);
    level = &halvings[k];
  }
  skin_lookup_->mask_bgr(*level, masks_[camera]);
}

const std::vector<cv::Mat>& HandTracker::mask_integrals() const {
  return skin_lookup_ ? occupancy_q16_.mask_integrals() : occupancy_.mask_integrals();
}

void HandTracker::refine(HandObservation& hand, const std::optional<cv::Vec3d>& prediction_m,
                         const std::optional<cv::Vec3d>& own_m,
                         const std::optional<cv::Vec3d>& other_m,
                         const std::optional<cv::Vec3d>& shoulder_m,
                         const std::optional<cv::Vec3d>& other_hand_m) {
  if (!hand.present) return;
  const RefinedHand refined =
      refinement_.refine(prediction_m.value_or(hand.position_m), mask_integrals(), own_m, other_m,
                         shoulder_m, other_hand_m);
  if (refined.likelihood <= config_.cell_prior) return;
  hand.position_m = refined.position_m;
  hand.peak_likelihood = refined.likelihood;
}

void HandTracker::separate_collapsed_hands(const HandObservations& grid_estimates,
                                           const HandSeeds& seeds) {
  HandObservation& left = observations_.left;
  HandObservation& right = observations_.right;
  if (!left.present || !right.present ||
      cv::norm(left.position_m - right.position_m) >= config_.collapsed_hands_m) {
    return;
  }
  // Both searches settled on one hand; the one whose grid estimate lies farther from that point
  // searches again, restricted to its side of the two grid estimates.
  const bool redo_left = cv::norm(grid_estimates.left.position_m - left.position_m) >
                         cv::norm(grid_estimates.right.position_m - right.position_m);
  if (redo_left) {
    left = grid_estimates.left;
    refine(left, seeds.left_m, grid_estimates.left.position_m, grid_estimates.right.position_m,
           config_.left_shoulder_m, seeds.right_m);
  } else {
    right = grid_estimates.right;
    refine(right, seeds.right_m, grid_estimates.right.position_m, grid_estimates.left.position_m,
           config_.right_shoulder_m, seeds.left_m);
  }
}

void HandTracker::keep_hands_apart() {
  if (!left_.confirmed() || !right_.confirmed()) return;
  const cv::Vec3d left_m = left_.position_m();
  const cv::Vec3d right_m = right_.position_m();
  if (cv::norm(left_m - right_m) >= config_.hands_meeting_m) return;
  left_.stop_approach(right_m);
  right_.stop_approach(left_m);
}

void HandTracker::meeting_sides(cv::Vec3d& left_m, cv::Vec3d& right_m) const {
  if (!config_.meeting_sides_across_shoulders || !config_.left_shoulder_m ||
      !config_.right_shoulder_m) {
    return;
  }
  cv::Vec3d across = *config_.right_shoulder_m - *config_.left_shoulder_m;
  across[2] = 0.0;
  const double length_m = cv::norm(across);
  if (length_m <= 0.0) return;
  across /= length_m;
  // The refinement's side test only needs two points mirrored about the dividing plane.
  const cv::Vec3d middle_m = 0.5 * (left_m + right_m);
  left_m = middle_m - 0.01 * across;
  right_m = middle_m + 0.01 * across;
}

bool HandTracker::joined_by_skin(const cv::Vec3d& from_m, const cv::Vec3d& to_m) const {
  // Sampled at the refinement's coarse step, and a gap is what no cell would be a candidate for.
  const int steps = std::max(
      1, static_cast<int>(std::ceil(cv::norm(to_m - from_m) / config_.refinement.search_step_m)));
  for (int k = 0; k <= steps; ++k) {
    const cv::Vec3d p = from_m + (static_cast<double>(k) / steps) * (to_m - from_m);
    if (refinement_.likelihood_at(p, mask_integrals()) <= config_.cell_prior) return false;
  }
  return true;
}

int HandTracker::claim_unfollowed_hand(const HandSeeds& seeds) {
  if (!seeds.left_m || !seeds.right_m || !left_.confirmed() || !right_.confirmed() ||
      cv::norm(left_.position_m() - right_.position_m()) >= config_.exclusive_search_m) {
    return -1;
  }
  HandObservation* clusters[2] = {&observations_.left, &observations_.right};
  for (int k = 0; k < 2; ++k) {
    const HandObservation& far = *clusters[k];
    const HandObservation& near = *clusters[1 - k];
    if (!far.present || !near.present) continue;
    if (cv::norm(far.position_m - *seeds.left_m) <= config_.unfollowed_hand_m ||
        cv::norm(far.position_m - *seeds.right_m) <= config_.unfollowed_hand_m) {
      continue;
    }
    int hand = far.position_m[0] < config_.split.worker_midline_x_m ? 0 : 1;
    if (config_.left_shoulder_m && config_.right_shoulder_m) {
      hand = cv::norm(far.position_m - *config_.left_shoulder_m) <=
                     cv::norm(far.position_m - *config_.right_shoulder_m)
                 ? 0
                 : 1;
    }
    // A bare forearm is a cluster of its own too, and with the hands together its elbow end lies
    // beyond unfollowed_hand_m: skin all the way from that hand's prediction makes it the
    // followed hand's own arm, not a hand neither track follows (n1004, docs/accuracy.md).
    if (joined_by_skin(hand == 0 ? *seeds.left_m : *seeds.right_m, far.position_m)) continue;
    if (hand != k) std::swap(observations_.left, observations_.right);
    return hand;
  }
  return -1;
}

void HandTracker::suppress_duplicate_start(HandObservation& hand, const HandTrack& track,
                                           const std::optional<cv::Vec3d>& other_prediction_m) {
  // A hand that left the volume must not come back as a second track on the hand still tracked:
  // the split readily halves one hand's cells when it has only one seed.
  if (!hand.present || track.phase() != HandTrack::Phase::idle || !other_prediction_m) return;
  if (cv::norm(hand.position_m - *other_prediction_m) < config_.new_track_separation_m) {
    hand.present = false;
  }
}

TrackedHands HandTracker::update(const std::vector<cv::Mat>& bgr_images, std::int64_t t_us) {
  return update(bgr_images, ImageFormat::bgr, t_us);
}

TrackedHands HandTracker::update(const std::vector<cv::Mat>& images, ImageFormat format,
                                 std::int64_t t_us) {
  return update(images, std::span<const ImageFormat>(&format, 1), t_us);
}

TrackedHands HandTracker::update(const std::vector<cv::Mat>& images,
                                 std::span<const ImageFormat> formats, std::int64_t t_us) {
  if (images.size() != rig_.cameras.size()) {
    throw std::invalid_argument("hand tracker: got " + std::to_string(images.size()) +
                                " images for " + std::to_string(rig_.cameras.size()) + " cameras");
  }
  if (formats.size() != 1 && formats.size() != images.size()) {
    throw std::invalid_argument("hand tracker: got " + std::to_string(formats.size()) +
                                " formats for " + std::to_string(images.size()) + " images");
  }
  const cv::Size calibrated(rig_.image_width, rig_.image_height);
  int present = 0;
  for (std::size_t c = 0; c < images.size(); ++c) {
    const cv::Mat& image = images[c];
    if (image.empty()) {
      frame_masks_[c].release();
      continue;
    }
    ++present;
    const ImageFormat format = formats[formats.size() == 1 ? 0 : c];
    int shrunk = 0;
    while (shrunk <= config_.scale_level &&
           picture_size(image, format) != scaled_size(calibrated, shrunk)) {
      ++shrunk;
    }
    if (!has_layout(image, format) || shrunk > config_.scale_level) {
      throw std::invalid_argument(
          "hand tracker: image of camera " + std::to_string(c) + " is not a " +
          std::to_string(calibrated.width) + "x" + std::to_string(calibrated.height) +
          " image of its format, nor that size shrunk by a power of two up to 2^" +
          std::to_string(config_.scale_level));
    }
    segment(image, format, config_.scale_level - shrunk, c);
    frame_masks_[c] = masks_[c];
  }
  if (present == 0) throw std::invalid_argument("hand tracker: no camera in the frame set");
  if (skin_lookup_) {
    occupancy_q16_.compute(rectangles_, frame_masks_, likelihood_q16_);
    likelihood_.resize(likelihood_q16_.size());
    for (std::size_t cell = 0; cell < likelihood_q16_.size(); ++cell) {
      likelihood_[cell] = static_cast<float>(likelihood_q16_[cell]) / kOneQ16;
    }
  } else {
    occupancy_.compute(rectangles_, frame_masks_, likelihood_);
  }
  const int needed = std::min(config_.min_cameras_seeing, static_cast<int>(rig_.cameras.size()));
  one_camera_ = present < needed;
  if (one_camera_) {
    const auto camera =
        static_cast<std::size_t>(std::find_if(frame_masks_.begin(), frame_masks_.end(),
                                              [](const cv::Mat& m) { return !m.empty(); }) -
                                 frame_masks_.begin());
    step_one_camera(camera, t_us);
    return {estimate_of(0, left_, t_us), estimate_of(1, right_, t_us)};
  }

  keep_hands_apart();
  const HandSeeds seeds{left_.predicted_position_m(t_us), right_.predicted_position_m(t_us)};
  observations_ = candidates_.split(likelihood_, config_.cell_prior, seeds);
  // A track's prediction is a better place to search than the grid estimate: where the hands'
  // views cross, two cameras also see skin at "ghost" points that no hand occupies.
  const HandObservations grid_estimates = observations_;
  std::optional<cv::Vec3d> left_side_m, right_side_m;
  if (left_.phase() != HandTrack::Phase::idle && right_.phase() != HandTrack::Phase::idle &&
      cv::norm(left_.position_m() - right_.position_m()) < config_.exclusive_search_m) {
    left_side_m = left_.position_m();
    right_side_m = right_.position_m();
    meeting_sides(*left_side_m, *right_side_m);
  }
  const int unfollowed = claim_unfollowed_hand(seeds);
  if (unfollowed != 0) {
    refine(observations_.left, seeds.left_m, left_side_m, right_side_m, config_.left_shoulder_m,
           seeds.right_m);
  }
  if (unfollowed != 1) {
    refine(observations_.right, seeds.right_m, right_side_m, left_side_m, config_.right_shoulder_m,
           seeds.left_m);
  }
  if (unfollowed < 0) separate_collapsed_hands(grid_estimates, seeds);
  suppress_duplicate_start(observations_.left, left_, seeds.right_m);
  suppress_duplicate_start(observations_.right, right_, seeds.left_m);
  left_.step(t_us, measured(observations_.left), observations_.left.peak_likelihood);
  right_.step(t_us, measured(observations_.right), observations_.right.peak_likelihood);
  for (int hand = 0; hand < 2; ++hand) {
    const HandTrack& track = hand == 0 ? left_ : right_;
    if (track.confirmed()) {
      depth_anchor_m_[hand] = track.position_m();
      depth_anchor_t_us_[hand] = t_us;
    } else {
      depth_anchor_m_[hand].reset();
    }
  }
  return {estimate_of(0, left_, t_us), estimate_of(1, right_, t_us)};
}

void HandTracker::step_one_camera(std::size_t camera, std::int64_t t_us) {
  // No grid candidates: the one camera's likelihood is smeared along its lines of sight, and a
  // hand first seen now has no depth to hold, so no track starts.
  observations_ = {};
  HandObservation* observed[2] = {&observations_.left, &observations_.right};
  HandTrack* tracks[2] = {&left_, &right_};
  for (int hand = 0; hand < 2; ++hand) {
    HandTrack& track = *tracks[hand];
    const auto prediction_m = track.predicted_position_m(t_us);
    if (!track.confirmed() || !prediction_m || !depth_anchor_m_[hand]) {
      track.step(t_us, std::nullopt, 0.f);
      continue;
    }
    const double depth_m = to_camera(rig_.cameras[camera], *depth_anchor_m_[hand])[2];
    const OneCameraFix fix = one_camera_search_.search(
        camera, *prediction_m, depth_m, mask_integrals()[camera], config_.cell_prior);
    if (!fix.found) {
      track.step(t_us, std::nullopt, 0.f);
      continue;
    }
    observed[hand]->present = true;
    observed[hand]->position_m = fix.position_m;
    observed[hand]->peak_likelihood = fix.likelihood;
    const double held_s = static_cast<double>(t_us - depth_anchor_t_us_[hand]) * 1e-6;
    track.step(t_us, fix.position_m, fix.likelihood,
               RayUncertainty{fix.ray_m, one_camera_search_.depth_sigma_m(held_s)});
  }
}

HandEstimate HandTracker::estimate_of(int hand, const HandTrack& track, std::int64_t t_us) const {
  HandEstimate out;
  if (!track.confirmed()) return out;
  out.valid = true;
  // The thumb's skin on each palm's inner side draws the estimate towards the midline.
  const double outward_x = hand == 0 ? -1.0 : 1.0;
  out.position_m = track.position_m() + config_.palm_offset_m +
                   cv::Vec3d(outward_x * config_.palm_outward_offset_m, 0.0, 0.0);
  out.velocity_m_s = track.velocity_m_s();
  out.confidence = track.confidence();
  out.one_camera = one_camera_;
  out.position_sigma_m = config_.track.kalman.measurement_sigma_m;
  if (one_camera_) {
    const double held_s = static_cast<double>(t_us - depth_anchor_t_us_[hand]) * 1e-6;
    out.position_sigma_m = one_camera_search_.depth_sigma_m(held_s);
  }
  return out;
}

}  // namespace handgrid::tracker
