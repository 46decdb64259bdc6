// Screen rectangles: the expected image footprint of a hand at every grid cell in every camera,
// computed once from the calibration (paper section III).
#pragma once

#include "algorithms/geometry/camera_model.hpp"
#include "algorithms/tracker/grid_spec.hpp"

#include <optional>
#include <vector>

namespace handgrid::tracker {

// Pixel rectangle [x0, x1) x [y0, y1) in the image of one scale-space level. An invisible
// rectangle has area_px == 0 and is never evaluated.
struct ScreenRectangle {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
  int area_px = 0;
  bool visible() const { return area_px > 0; }
};

// The screen rectangle of a hand cube of side `side_m` centred anywhere, in the image at `level`
// of a camera whose full-resolution images are `full_size_px`; nullopt when invisible.
std::optional<ScreenRectangle> project_hand_cube(const CameraCalibration& camera,
                                                 const cv::Vec3d& centre_m, double side_m,
                                                 cv::Size full_size_px, int level);

// project_hand_cube for one camera, side and level, equal to it bit for bit: the scale factors are
// worked out once, each corner is moved to camera coordinates once (the definition does it twice,
// for the depth test and the projection) and no call leaves this function. The sub-cell
// refinement projects a few thousand cubes per frame pair.
class HandCubeProjection {
 public:
  HandCubeProjection(const CameraCalibration& camera, double side_m, cv::Size full_size_px,
                     int level);
  std::optional<ScreenRectangle> operator()(const cv::Vec3d& centre_m) const;

 private:
  CameraCalibration camera_;
  double half_m_;
  cv::Size size_px_;  // at level
  double scale_x_;
  double scale_y_;
};

class ScreenRectangles {
 public:
  // Projects the 8 corners of a hand cube centred on each cell and keeps their bounding box, in
  // pixels of the image at `scale_level`. A pixel belongs to the box when more than half of it
  // is covered. Invisible when a corner is not in front of the camera or the box misses the
  // image; truncated to the image otherwise.
  static ScreenRectangles build(const RigCalibration& rig, const GridSpec& grid, int scale_level);

  int camera_count() const { return camera_count_; }
  int cell_count() const { return cell_count_; }
  int scale_level() const { return scale_level_; }
  cv::Size image_size_px() const { return image_size_px_; }  // at scale_level
  const ScreenRectangle& at(int camera, int cell) const {
    return rectangles_[static_cast<std::size_t>(camera) * cell_count_ + cell];
  }

 private:
  int camera_count_ = 0;
  int cell_count_ = 0;
  int scale_level_ = 0;
  cv::Size image_size_px_;
  std::vector<ScreenRectangle> rectangles_;  // camera-major
};

}  // namespace handgrid::tracker
