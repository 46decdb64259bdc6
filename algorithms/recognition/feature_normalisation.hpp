// Per-dimension standardisation of features, fitted on the training frames, so that one variance
// floor means the same on velocities (m/s), jerks (m/s^3) and zone activations.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace handgrid::recognition {

struct FeatureNormalisation {
  Eigen::VectorXd mean;
  Eigen::VectorXd scale;  // divides (x - mean); never zero

  static FeatureNormalisation fit(const std::vector<Eigen::MatrixXd>& sequences);
  // Columns are frames.
  Eigen::MatrixXd apply(const Eigen::MatrixXd& features) const;
};

}  // namespace handgrid::recognition
