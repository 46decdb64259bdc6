// Undistorts the full pixel grid once; per-frame culling then needs no distortion model at all.
#include "simulator/render/camera_rays.hpp"

#include <opencv2/calib3d.hpp>

#include <algorithm>

namespace handgrid::sim {

CameraRays make_camera_rays(const CameraCalibration& camera, int width, int height) {
  CameraRays rays;
  rays.camera = camera;
  rays.width = width;
  rays.height = height;
  rays.tiles_x = (width + kTilePx - 1) / kTilePx;
  rays.tiles_y = (height + kTilePx - 1) / kTilePx;
  rays.centre_m = camera_centre_m(camera);

  std::vector<cv::Point2f> pixels;
  pixels.reserve(static_cast<std::size_t>(width) * height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u)
      pixels.emplace_back(static_cast<float>(u), static_cast<float>(v));
  }
  std::vector<cv::Point2f> undistorted;
  cv::undistortPoints(pixels, undistorted, cv::Mat(camera.K), cv::Mat(camera.D), cv::noArray(),
                      cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-9));

  const cv::Matx33d camera_to_world = camera.R.t();
  rays.direction.resize(pixels.size());
  rays.normalised.resize(pixels.size());
  rays.tiles.assign(static_cast<std::size_t>(rays.tiles_x) * rays.tiles_y,
                    {1e9f, 1e9f, -1e9f, -1e9f, false});
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      const cv::Point2f n = undistorted[i];
      rays.normalised[i] = {n.x, n.y};
      const cv::Vec3d d = cv::normalize(camera_to_world * cv::Vec3d(n.x, n.y, 1.0));
      rays.direction[i] = cv::Vec3f(d);
      NormalisedRect& tile =
          rays.tiles[static_cast<std::size_t>(v / kTilePx) * rays.tiles_x + u / kTilePx];
      tile.x0 = std::min(tile.x0, n.x);
      tile.y0 = std::min(tile.y0, n.y);
      tile.x1 = std::max(tile.x1, n.x);
      tile.y1 = std::max(tile.y1, n.y);
    }
  }
  return rays;
}

NormalisedRect normalised_bounds(const CameraRays& rays, const Box& b) {
  NormalisedRect rect{1e9f, 1e9f, -1e9f, -1e9f, false};
  for (int corner = 0; corner < 8; ++corner) {
    const cv::Vec3d world((corner & 1) ? b.max_m[0] : b.min_m[0],
                          (corner & 2) ? b.max_m[1] : b.min_m[1],
                          (corner & 4) ? b.max_m[2] : b.min_m[2]);
    const cv::Vec3d c = to_camera(rays.camera, world);
    // Projection of a convex box is the hull of its corners only when all lie in front.
    if (c[2] < 0.02) return {0.0f, 0.0f, 0.0f, 0.0f, true};
    const auto x = static_cast<float>(c[0] / c[2]);
    const auto y = static_cast<float>(c[1] / c[2]);
    rect.x0 = std::min(rect.x0, x);
    rect.y0 = std::min(rect.y0, y);
    rect.x1 = std::max(rect.x1, x);
    rect.y1 = std::max(rect.y1, y);
  }
  return rect;
}

}  // namespace handgrid::sim
