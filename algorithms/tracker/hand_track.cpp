// Track start, coasting and loss for one hand.
#include "algorithms/tracker/hand_track.hpp"

#include <algorithm>

namespace handgrid::tracker {
namespace {

double seconds_between(std::int64_t from_us, std::int64_t to_us) {
  return static_cast<double>(to_us - from_us) * 1e-6;
}

}  // namespace

HandTrack::HandTrack(const GridSpec& volume, const HandTrackConfig& config)
    : volume_(volume), config_(config), filter_(config.kalman) {}

std::optional<cv::Vec3d> HandTrack::predicted_position_m(std::int64_t t_us) const {
  if (phase_ == Phase::idle) return std::nullopt;
  return filter_.position_m() + seconds_between(filter_t_us_, t_us) * filter_.velocity_m_s();
}

void HandTrack::step(std::int64_t t_us, const std::optional<cv::Vec3d>& measurement_m,
                     float quality, const std::optional<RayUncertainty>& along_ray) {
  if (phase_ == Phase::idle) {
    if (measurement_m) start(t_us, *measurement_m, quality);
    return;
  }
  // Time going backwards (a restarted recording) is treated as no elapsed time.
  filter_.predict(std::max(0.0, seconds_between(filter_t_us_, t_us)));
  filter_t_us_ = std::max(filter_t_us_, t_us);

  if (measurement_m && filter_.update(*measurement_m, along_ray)) {
    last_measurement_t_us_ = t_us;
    quality_ = quality;
    if (++detections_ >= config_.start_detections) phase_ = Phase::confirmed;
    return;
  }
  if (phase_ == Phase::tentative) {
    // A tentative track needs consecutive consistent detections; start over from whatever was
    // seen now.
    reset();
    if (measurement_m) start(t_us, *measurement_m, quality);
    return;
  }
  if (seconds_between(last_measurement_t_us_, t_us) > config_.loss_timeout_s ||
      !inside_volume(filter_.position_m())) {
    reset();
  }
}

void HandTrack::stop_approach(const cv::Vec3d& position_m) {
  if (phase_ == Phase::idle) return;
  filter_.stop_motion_along(position_m - filter_.position_m());
}

float HandTrack::confidence() const {
  if (phase_ == Phase::idle) return 0.f;
  const double coasting_s = seconds_between(last_measurement_t_us_, filter_t_us_);
  const double fade = std::clamp(1.0 - coasting_s / config_.loss_timeout_s, 0.0, 1.0);
  return static_cast<float>(quality_ * fade);
}

void HandTrack::start(std::int64_t t_us, const cv::Vec3d& measurement_m, float quality) {
  filter_.initialise(measurement_m);
  filter_t_us_ = t_us;
  last_measurement_t_us_ = t_us;
  quality_ = quality;
  detections_ = 1;
  phase_ = config_.start_detections <= 1 ? Phase::confirmed : Phase::tentative;
}

void HandTrack::reset() {
  phase_ = Phase::idle;
  detections_ = 0;
  quality_ = 0.f;
}

bool HandTrack::inside_volume(const cv::Vec3d& position_m) const {
  GridSpec padded = volume_;
  padded.origin_m -= cv::Vec3d::all(config_.volume_margin_m);
  padded.size_m += cv::Vec3d::all(2.0 * config_.volume_margin_m);
  return padded.contains(position_m);
}

}  // namespace handgrid::tracker
