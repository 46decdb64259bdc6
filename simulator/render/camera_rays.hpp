// Per-camera tables built once: the world ray of every (distorted) pixel and the extent of each
// screen tile in undistorted normalised coordinates, against which primitives are culled.
#pragma once

#include "algorithms/geometry/camera_model.hpp"
#include "simulator/workbench_layout.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace handgrid::sim {

inline constexpr int kTilePx = 16;

// Rectangle in normalised image coordinates (x/z, y/z in the camera frame).
struct NormalisedRect {
  float x0 = 0.0f, y0 = 0.0f, x1 = 0.0f, y1 = 0.0f;
  bool whole_image = false;  // unbounded, or reaching behind the camera
  bool overlaps(const NormalisedRect& other) const {
    return whole_image || other.whole_image ||
           (x0 <= other.x1 && other.x0 <= x1 && y0 <= other.y1 && other.y0 <= y1);
  }
  bool contains(float x, float y) const {
    return whole_image || (x >= x0 && x <= x1 && y >= y0 && y <= y1);
  }
};

struct CameraRays {
  CameraCalibration camera;
  int width = 0;
  int height = 0;
  int tiles_x = 0;
  int tiles_y = 0;
  cv::Vec3d centre_m;
  std::vector<cv::Vec3f> direction;   // unit world ray per pixel, row-major
  std::vector<cv::Vec2f> normalised;  // undistorted normalised coordinates per pixel
  std::vector<NormalisedRect> tiles;  // row-major over tiles
};

CameraRays make_camera_rays(const CameraCalibration& camera, int width, int height);

// Conservative normalised-coordinate bounds of a world box seen by this camera.
NormalisedRect normalised_bounds(const CameraRays& rays, const Box& world_box);

}  // namespace handgrid::sim
