// Kalman predict/update for the constant-velocity hand model.
#include "algorithms/tracker/hand_kalman.hpp"

#include <Eigen/Cholesky>

namespace handgrid::tracker {
namespace {

using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

Vector3 to_eigen(const cv::Vec3d& v) { return {v[0], v[1], v[2]}; }

}  // namespace

HandKalman::HandKalman(const HandKalmanConfig& config) : config_(config) {}

void HandKalman::initialise(const cv::Vec3d& position_m) {
  x_.setZero();
  x_.head<3>() = to_eigen(position_m);
  p_.setZero();
  const double r = config_.measurement_sigma_m * config_.measurement_sigma_m;
  const double v = config_.initial_velocity_sigma_m_s * config_.initial_velocity_sigma_m_s;
  p_.topLeftCorner<3, 3>() = r * Matrix3::Identity();
  p_.bottomRightCorner<3, 3>() = v * Matrix3::Identity();
}

void HandKalman::predict(double dt_s) {
  Covariance f = Covariance::Identity();
  f.topRightCorner<3, 3>() = dt_s * Matrix3::Identity();
  // Discrete white-noise acceleration: a constant random acceleration over each interval.
  const double q = config_.acceleration_sigma_m_s2 * config_.acceleration_sigma_m_s2;
  const double dt2 = dt_s * dt_s;
  Covariance noise = Covariance::Zero();
  noise.topLeftCorner<3, 3>() = q * dt2 * dt2 / 4.0 * Matrix3::Identity();
  noise.topRightCorner<3, 3>() = q * dt2 * dt_s / 2.0 * Matrix3::Identity();
  noise.bottomLeftCorner<3, 3>() = q * dt2 * dt_s / 2.0 * Matrix3::Identity();
  noise.bottomRightCorner<3, 3>() = q * dt2 * Matrix3::Identity();
  x_ = f * x_;
  p_ = f * p_ * f.transpose() + noise;
}

void HandKalman::stop_motion_along(const cv::Vec3d& direction) {
  const double length = cv::norm(direction);
  if (length <= 0.0) return;
  const Vector3 d = to_eigen(direction) / length;
  const double along = x_.tail<3>().dot(d);
  if (along > 0.0) x_.tail<3>() -= along * d;
}

Matrix3 HandKalman::measurement_noise(const std::optional<RayUncertainty>& along_ray) const {
  const double across = config_.measurement_sigma_m * config_.measurement_sigma_m;
  Matrix3 r = across * Matrix3::Identity();
  if (along_ray) {
    const Vector3 d = to_eigen(along_ray->ray_m).normalized();
    r += (along_ray->sigma_m * along_ray->sigma_m - across) * d * d.transpose();
  }
  return r;
}

double HandKalman::gate_distance2(const cv::Vec3d& position_m,
                                  const std::optional<RayUncertainty>& along_ray) const {
  const Vector3 innovation = to_eigen(position_m) - x_.head<3>();
  const Matrix3 s = p_.topLeftCorner<3, 3>() + measurement_noise(along_ray);
  return innovation.dot(s.ldlt().solve(innovation));
}

bool HandKalman::update(const cv::Vec3d& position_m,
                        const std::optional<RayUncertainty>& along_ray) {
  if (gate_distance2(position_m, along_ray) > config_.gate_chi2) return false;
  const Vector3 innovation = to_eigen(position_m) - x_.head<3>();
  const Matrix3 r = measurement_noise(along_ray);
  const Matrix3 s = p_.topLeftCorner<3, 3>() + r;
  // H = [I 0], so H P is the top 3x6 block of P; K = P H^T S^-1 = (S^-1 H P)^T as S and P are
  // symmetric.
  const Eigen::Matrix<double, 6, 3> gain = s.ldlt().solve(p_.topRows<3>()).transpose();
  x_ += gain * innovation;
  Covariance kh = Covariance::Zero();
  kh.leftCols<3>() = gain;
  const Covariance i_kh = Covariance::Identity() - kh;
  // Joseph form keeps P symmetric and positive definite.
  p_ = i_kh * p_ * i_kh.transpose() + gain * r * gain.transpose();
  return true;
}

}  // namespace handgrid::tracker
