// Projection and back-projection with OpenCV's distortion model.
#include "algorithms/geometry/camera_model.hpp"

#include <opencv2/calib3d.hpp>

namespace handgrid {

cv::Vec3d to_camera(const CameraCalibration& camera, const cv::Vec3d& world_m) {
  return camera.R * world_m + camera.t;
}

cv::Vec3d camera_centre_m(const CameraCalibration& camera) { return -(camera.R.t() * camera.t); }

cv::Point2d project(const CameraCalibration& camera, const cv::Vec3d& world_m) {
  const cv::Vec3d c = to_camera(camera, world_m);
  const double x = c[0] / c[2];
  const double y = c[1] / c[2];
  const double r2 = x * x + y * y;
  const double k1 = camera.D[0], k2 = camera.D[1], p1 = camera.D[2], p2 = camera.D[3],
               k3 = camera.D[4];
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
  return {camera.K(0, 0) * xd + camera.K(0, 1) * yd + camera.K(0, 2),
          camera.K(1, 1) * yd + camera.K(1, 2)};
}

cv::Vec3d pixel_ray_world(const CameraCalibration& camera, const cv::Point2d& pixel) {
  std::vector<cv::Point2d> in{pixel}, out;
  cv::undistortPoints(in, out, cv::Mat(camera.K), cv::Mat(camera.D));
  const cv::Vec3d ray_camera(out[0].x, out[0].y, 1.0);
  return cv::normalize(camera.R.t() * ray_camera);
}

}  // namespace handgrid
