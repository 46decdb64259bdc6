// Ray-traceable shapes of the simulated workbench: intersection, surface normal and world bounds.
#pragma once

#include "simulator/workbench_layout.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <limits>

namespace handgrid::sim {

enum class Shape : std::uint8_t {
  sphere,     // centre_m, radius_m
  capsule,    // centre_m .. end_m, radius_m
  ellipsoid,  // centre_m, axes (rows: local axes in world), half_extent_m = radii
  box,        // centre_m, axes, half_extent_m
  room,       // axis-aligned box seen from inside: centre_m, half_extent_m; six materials in the
              // order -x, +x, -y, +y, -z (floor), +z (ceiling) wall
};

struct Primitive {
  Shape shape = Shape::sphere;
  cv::Vec3d centre_m{};
  cv::Vec3d end_m{};
  double radius_m = 0.0;
  cv::Matx33d axes = cv::Matx33d::eye();
  cv::Vec3d half_extent_m{};
  int material = 0;           // index into the scene's material table (room: first of six)
  bool moving = false;        // part of the worker or carried by them: re-rendered for motion blur
  bool axis_aligned = false;  // box or room with identity axes: skips the rotation
};

Primitive make_sphere(const cv::Vec3d& centre_m, double radius_m, int material);
Primitive make_capsule(const cv::Vec3d& a_m, const cv::Vec3d& b_m, double radius_m, int material);
Primitive make_ellipsoid(const cv::Vec3d& centre_m, const cv::Matx33d& axes,
                         const cv::Vec3d& radii_m, int material);
Primitive make_box(const cv::Vec3d& centre_m, const cv::Matx33d& axes,
                   const cv::Vec3d& half_extent_m, int material);
Primitive make_axis_box(const Box& box, int material);
Primitive make_room(const Box& box, int first_material);

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

// Distance along the unit ray to the first surface in front of the origin, or kNoHit.
double intersect(const Primitive& primitive, const cv::Vec3d& origin, const cv::Vec3d& direction);

struct SurfacePoint {
  cv::Vec3d position_m;
  cv::Vec3d normal;        // unit, facing the ray
  double segment_u = 0.0;  // capsule: where along the axis (0 start, 1 end)
  int material = 0;
};

SurfacePoint surface_at(const Primitive& primitive, const cv::Vec3d& origin,
                        const cv::Vec3d& direction, double distance);

// Axis-aligned world bounds; unbounded() for shapes that surround the camera.
Box world_bounds(const Primitive& primitive);
bool is_unbounded(const Primitive& primitive);

}  // namespace handgrid::sim
