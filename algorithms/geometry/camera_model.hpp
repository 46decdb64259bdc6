// Pinhole camera with OpenCV's five-coefficient distortion, posed world -> camera (formats.md).
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace handgrid {

struct CameraCalibration {
  cv::Matx33d K = cv::Matx33d::eye();  // intrinsics, pixels
  cv::Vec<double, 5> D{};              // k1 k2 p1 p2 k3
  cv::Matx33d R = cv::Matx33d::eye();  // rotation world -> camera
  cv::Vec3d t{};                       // translation world -> camera, metres
};

struct RigCalibration {
  int image_width = 640;
  int image_height = 480;
  std::vector<CameraCalibration> cameras;
};

// World point (metres) to camera coordinates R*X + t.
cv::Vec3d to_camera(const CameraCalibration& camera, const cv::Vec3d& world_m);
// Camera centre in the world frame, -R^T t.
cv::Vec3d camera_centre_m(const CameraCalibration& camera);
// Pixel coordinates with cv::projectPoints conventions. Only meaningful when the point is in front
// of the camera (to_camera(...)[2] > 0).
cv::Point2d project(const CameraCalibration& camera, const cv::Vec3d& world_m);
// Unit viewing ray, in the world frame, through a (distorted) pixel.
cv::Vec3d pixel_ray_world(const CameraCalibration& camera, const cv::Point2d& pixel);

}  // namespace handgrid
