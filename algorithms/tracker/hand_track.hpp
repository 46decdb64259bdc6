// Life cycle of one hand's track around its Kalman filter: start after consistent detections,
// coast through missed frames, end on timeout or when the hand leaves the volume.
#pragma once

#include "algorithms/tracker/grid_spec.hpp"
#include "algorithms/tracker/hand_kalman.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>

namespace handgrid::tracker {

struct HandTrackConfig {
  HandKalmanConfig kalman;
  int start_detections = 3;       // consecutive gated detections before a track is reported
  double loss_timeout_s = 0.5;    // coasting longer than this without a measurement ends the track
  double volume_margin_m = 0.05;  // a prediction this far outside the volume ends the track
};

class HandTrack {
 public:
  enum class Phase { idle, tentative, confirmed };

  HandTrack(const GridSpec& volume, const HandTrackConfig& config = {});

  // Position the track expects at t_us, for seeding the next split; nullopt when idle.
  std::optional<cv::Vec3d> predicted_position_m(std::int64_t t_us) const;

  // Advances to t_us and applies the measurement (nullopt = hand not seen). `quality` in [0, 1]
  // is how strongly the measurement was seen; it feeds the reported confidence. `along_ray`:
  // the measurement came from one camera and says little along its line of sight.
  void step(std::int64_t t_us, const std::optional<cv::Vec3d>& measurement_m, float quality,
            const std::optional<RayUncertainty>& along_ray = std::nullopt);

  // Removes the track's velocity towards `position_m` (the other hand): two hands that meet stop
  // at each other, so a constant-velocity prediction must not carry one into the other.
  void stop_approach(const cv::Vec3d& position_m);

  Phase phase() const { return phase_; }
  bool confirmed() const { return phase_ == Phase::confirmed; }
  cv::Vec3d position_m() const { return filter_.position_m(); }
  cv::Vec3d velocity_m_s() const { return filter_.velocity_m_s(); }
  // Last measurement quality, fading linearly to 0 over the loss timeout while coasting.
  float confidence() const;

 private:
  void start(std::int64_t t_us, const cv::Vec3d& measurement_m, float quality);
  void reset();
  bool inside_volume(const cv::Vec3d& position_m) const;

  GridSpec volume_;
  HandTrackConfig config_;
  HandKalman filter_;
  Phase phase_ = Phase::idle;
  int detections_ = 0;
  std::int64_t filter_t_us_ = 0;
  std::int64_t last_measurement_t_us_ = 0;
  float quality_ = 0.f;
};

}  // namespace handgrid::tracker
