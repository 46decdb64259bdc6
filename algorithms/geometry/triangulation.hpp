// Linear (DLT) triangulation of one world point from its pixels in several calibrated views.
#pragma once

#include "algorithms/geometry/camera_model.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace handgrid {

// `pixels[i]` is the (distorted) pixel of the point in `cameras[i]`. Pixels are undistorted to
// normalised coordinates first, so the DLT works with the ideal pinhole [R | t]. Returns nullopt
// with fewer than two views or a degenerate configuration (point at infinity); throws
// std::invalid_argument when the two lists differ in length.
std::optional<cv::Vec3d> triangulate_point(const std::vector<CameraCalibration>& cameras,
                                           const std::vector<cv::Point2d>& pixels);

}  // namespace handgrid
