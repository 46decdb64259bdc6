#include "algorithms/recognition/feature_normalisation.hpp"

#include <cmath>
#include <stdexcept>

namespace handgrid::recognition {

FeatureNormalisation FeatureNormalisation::fit(const std::vector<Eigen::MatrixXd>& sequences) {
  if (sequences.empty()) throw std::invalid_argument("FeatureNormalisation::fit: no sequences");
  const Eigen::Index d = sequences.front().rows();
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(d), sum_sq = Eigen::VectorXd::Zero(d);
  double n = 0;
  for (const Eigen::MatrixXd& s : sequences) {
    sum += s.rowwise().sum();
    sum_sq += s.array().square().matrix().rowwise().sum();
    n += static_cast<double>(s.cols());
  }
  if (n < 2) throw std::invalid_argument("FeatureNormalisation::fit: fewer than two frames");
  FeatureNormalisation out;
  out.mean = sum / n;
  out.scale.resize(d);
  for (Eigen::Index i = 0; i < d; ++i) {
    const double var = sum_sq[i] / n - out.mean[i] * out.mean[i];
    // A dimension that never varies (a zone nobody entered) keeps unit scale.
    out.scale[i] = var > 1e-12 ? std::sqrt(var) : 1.0;
  }
  return out;
}

Eigen::MatrixXd FeatureNormalisation::apply(const Eigen::MatrixXd& features) const {
  return (features.colwise() - mean).array().colwise() / scale.array();
}

}  // namespace handgrid::recognition
