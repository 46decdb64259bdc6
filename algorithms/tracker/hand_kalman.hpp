// Constant-velocity Kalman filter with white-noise acceleration for one hand's 3D position.
#pragma once

#include <Eigen/Core>

#include <opencv2/core.hpp>

#include <optional>

namespace handgrid::tracker {

struct HandKalmanConfig {
  double acceleration_sigma_m_s2 = 8.0;  // white-noise acceleration; hands reach at ~5-10 m/s^2
  double measurement_sigma_m = 0.015;    // grid position noise per axis
  double initial_velocity_sigma_m_s = 0.5;
  // Squared Mahalanobis distance beyond which a measurement is an outlier (chi-square, 3 degrees
  // of freedom, 99.9 %).
  double gate_chi2 = 16.27;
};

// A measurement whose component along `ray_m` (a unit vector) is known only to `sigma_m`: one
// camera fixes the line of sight to a hand, not how far along it the hand is.
struct RayUncertainty {
  cv::Vec3d ray_m{0, 0, 1};
  double sigma_m = 0.1;
};

class HandKalman {
 public:
  using State = Eigen::Matrix<double, 6, 1>;  // x y z vx vy vz
  using Covariance = Eigen::Matrix<double, 6, 6>;

  explicit HandKalman(const HandKalmanConfig& config = {});

  // Starts at a measured position at rest, velocity uncertain.
  void initialise(const cv::Vec3d& position_m);
  void predict(double dt_s);
  // Squared Mahalanobis distance of a measurement from the predicted position; `along_ray`
  // widens the measurement noise along one direction (measurement_sigma_m across it).
  double gate_distance2(const cv::Vec3d& position_m,
                        const std::optional<RayUncertainty>& along_ray = std::nullopt) const;
  // Applies the measurement unless it falls outside the gate; returns whether it was applied.
  bool update(const cv::Vec3d& position_m,
              const std::optional<RayUncertainty>& along_ray = std::nullopt);

  // Removes the velocity component along `direction` (any length) when it is positive; the
  // position and the covariance stay as they are.
  void stop_motion_along(const cv::Vec3d& direction);

  cv::Vec3d position_m() const { return {x_(0), x_(1), x_(2)}; }
  cv::Vec3d velocity_m_s() const { return {x_(3), x_(4), x_(5)}; }
  const State& state() const { return x_; }
  const Covariance& covariance() const { return p_; }

 private:
  Eigen::Matrix3d measurement_noise(const std::optional<RayUncertainty>& along_ray) const;

  HandKalmanConfig config_;
  State x_ = State::Zero();
  Covariance p_ = Covariance::Identity();
};

}  // namespace handgrid::tracker
