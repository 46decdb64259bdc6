// Off-line projection of the hand cube to every cell and camera.
#include "algorithms/tracker/screen_rectangles.hpp"

#include "algorithms/tracker/scale_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace handgrid::tracker {
namespace {

// Points closer than this to the camera plane project unreliably; treat them as behind it.
constexpr double kMinDepth_m = 1e-3;

// The screen rectangle of a box of projected pixel centres spanning [u_min, u_max] x
// [v_min, v_max] in an image of `size_px`; nullopt when it misses the image.
std::optional<ScreenRectangle> box_rectangle(double u_min, double u_max, double v_min, double v_max,
                                             cv::Size size_px) {
  // Pixel i spans edge coordinates [i, i + 1), i.e. centre coordinates [i - 0.5, i + 0.5).
  // Rounding the box edges keeps the pixels that are more than half inside.
  auto edge = [](double centre_coordinate) {
    const double edge_coordinate = centre_coordinate + 0.5;
    return static_cast<long long>(std::floor(edge_coordinate + 0.5));
  };
  long long x0 = edge(u_min), x1 = edge(u_max), y0 = edge(v_min), y1 = edge(v_max);
  // A box smaller than a pixel still covers the pixel it lies in.
  x1 = std::max(x1, x0 + 1);
  y1 = std::max(y1, y0 + 1);
  if (x1 <= 0 || y1 <= 0 || x0 >= size_px.width || y0 >= size_px.height) return std::nullopt;
  ScreenRectangle r;
  r.x0 = static_cast<int>(std::max(x0, 0LL));
  r.y0 = static_cast<int>(std::max(y0, 0LL));
  r.x1 = static_cast<int>(std::min<long long>(x1, size_px.width));
  r.y1 = static_cast<int>(std::min<long long>(y1, size_px.height));
  r.area_px = (r.x1 - r.x0) * (r.y1 - r.y0);
  return r;
}

}  // namespace

std::optional<ScreenRectangle> project_hand_cube(const CameraCalibration& camera,
                                                 const cv::Vec3d& centre_m, double side_m,
                                                 cv::Size full_size_px, int level) {
  const cv::Size size_px = scaled_size(full_size_px, level);
  double u_min = std::numeric_limits<double>::infinity(), v_min = u_min;
  double u_max = -u_min, v_max = -u_min;
  const double half = side_m / 2.0;
  for (int corner = 0; corner < 8; ++corner) {
    const cv::Vec3d p =
        centre_m + cv::Vec3d((corner & 1) ? half : -half, (corner & 2) ? half : -half,
                             (corner & 4) ? half : -half);
    if (to_camera(camera, p)[2] < kMinDepth_m) return std::nullopt;
    const cv::Point2d px = to_scaled_pixel(project(camera, p), full_size_px, level);
    u_min = std::min(u_min, px.x);
    u_max = std::max(u_max, px.x);
    v_min = std::min(v_min, px.y);
    v_max = std::max(v_max, px.y);
  }
  return box_rectangle(u_min, u_max, v_min, v_max, size_px);
}

HandCubeProjection::HandCubeProjection(const CameraCalibration& camera, double side_m,
                                       cv::Size full_size_px, int level)
    : camera_(camera),
      half_m_(side_m / 2.0),
      size_px_(scaled_size(full_size_px, level)),
      scale_x_(static_cast<double>(size_px_.width) / full_size_px.width),
      scale_y_(static_cast<double>(size_px_.height) / full_size_px.height) {}

std::optional<ScreenRectangle> HandCubeProjection::operator()(const cv::Vec3d& centre_m) const {
  double u_min = std::numeric_limits<double>::infinity(), v_min = u_min;
  double u_max = -u_min, v_max = -u_min;
  const double half = half_m_;
  const CameraCalibration& camera = camera_;
  // The expressions of to_camera, project and to_scaled_pixel, in their order: the same
  // roundings (and, where the compiler fuses multiply-adds, the same fusions).
  const double k1 = camera.D[0], k2 = camera.D[1], p1 = camera.D[2], p2 = camera.D[3],
               k3 = camera.D[4];
  // A corner's coordinates take two values per axis, so the partial sums of R * p (cv::Matx
  // sums 0 + R(i, 0) * x + R(i, 1) * y + R(i, 2) * z, in that order) are shared between corners:
  // each is the same operation on the same operands as in to_camera.
  double axis[3][2];
  for (int k = 0; k < 3; ++k) {
    axis[k][0] = centre_m[k] + -half;
    axis[k][1] = centre_m[k] + half;
  }
  double sum_xy[3][4];
  for (int i = 0; i < 3; ++i) {
    for (int a = 0; a < 2; ++a) {
      const double sum_x = 0.0 + camera.R(i, 0) * axis[0][a];
      for (int b = 0; b < 2; ++b) sum_xy[i][a | b << 1] = sum_x + camera.R(i, 1) * axis[1][b];
    }
  }
  for (int corner = 0; corner < 8; ++corner) {
    const double z = axis[2][corner >> 2];
    cv::Vec3d c;
    for (int i = 0; i < 3; ++i) c[i] = (sum_xy[i][corner & 3] + camera.R(i, 2) * z) + camera.t[i];
    if (c[2] < kMinDepth_m) return std::nullopt;
    const double x = c[0] / c[2];
    const double y = c[1] / c[2];
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
    const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
    const cv::Point2d full_px(camera.K(0, 0) * xd + camera.K(0, 1) * yd + camera.K(0, 2),
                              camera.K(1, 1) * yd + camera.K(1, 2));
    const double u = (full_px.x + 0.5) * scale_x_ - 0.5;
    const double v = (full_px.y + 0.5) * scale_y_ - 0.5;
    u_min = std::min(u_min, u);
    u_max = std::max(u_max, u);
    v_min = std::min(v_min, v);
    v_max = std::max(v_max, v);
  }
  return box_rectangle(u_min, u_max, v_min, v_max, size_px_);
}

ScreenRectangles ScreenRectangles::build(const RigCalibration& rig, const GridSpec& grid,
                                         int scale_level) {
  const cv::Size full_size_px(rig.image_width, rig.image_height);
  ScreenRectangles out;
  out.camera_count_ = static_cast<int>(rig.cameras.size());
  out.cell_count_ = grid.cell_count();
  out.scale_level_ = scale_level;
  out.image_size_px_ = scaled_size(full_size_px, scale_level);
  out.rectangles_.resize(static_cast<std::size_t>(out.camera_count_) * out.cell_count_);
  for (int c = 0; c < out.camera_count_; ++c) {
    for (int cell = 0; cell < out.cell_count_; ++cell) {
      const auto r = project_hand_cube(rig.cameras[c], grid.cell_centre_m(cell), grid.hand_cube_m,
                                       full_size_px, scale_level);
      if (r) out.rectangles_[static_cast<std::size_t>(c) * out.cell_count_ + cell] = *r;
    }
  }
  return out;
}

}  // namespace handgrid::tracker
