// DLT triangulation: the null vector of the stacked cross-product constraints, found by SVD.
#include "algorithms/geometry/triangulation.hpp"

#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>

#include <cmath>
#include <stdexcept>

namespace handgrid {

std::optional<cv::Vec3d> triangulate_point(const std::vector<CameraCalibration>& cameras,
                                           const std::vector<cv::Point2d>& pixels) {
  if (cameras.size() != pixels.size()) {
    throw std::invalid_argument("triangulate_point: need one pixel per camera");
  }
  const int views = static_cast<int>(cameras.size());
  if (views < 2) return std::nullopt;
  Eigen::MatrixXd a(2 * views, 4);
  for (int i = 0; i < views; ++i) {
    const CameraCalibration& camera = cameras[i];
    std::vector<cv::Point2d> in{pixels[i]}, normalised;
    cv::undistortPoints(in, normalised, cv::Mat(camera.K), cv::Mat(camera.D));
    Eigen::Matrix<double, 3, 4> p;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) p(r, c) = camera.R(r, c);
      p(r, 3) = camera.t[r];
    }
    // Scale each view's rows to unit norm so no view dominates the least-squares solution.
    const Eigen::RowVector4d row_x = normalised[0].x * p.row(2) - p.row(0);
    const Eigen::RowVector4d row_y = normalised[0].y * p.row(2) - p.row(1);
    a.row(2 * i) = row_x / row_x.norm();
    a.row(2 * i + 1) = row_y / row_y.norm();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::Vector4d x = svd.matrixV().col(3);
  if (std::abs(x(3)) < 1e-12 * x.head<3>().norm()) return std::nullopt;
  return cv::Vec3d(x(0) / x(3), x(1) / x(3), x(2) / x(3));
}

}  // namespace handgrid
