// Closed-form ray intersections for spheres, capsules, ellipsoids, oriented boxes and the room.
#include "simulator/render/primitives.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::sim {

Primitive make_sphere(const cv::Vec3d& centre_m, double radius_m, int material) {
  Primitive p;
  p.shape = Shape::sphere;
  p.centre_m = centre_m;
  p.radius_m = radius_m;
  p.material = material;
  return p;
}

Primitive make_capsule(const cv::Vec3d& a_m, const cv::Vec3d& b_m, double radius_m, int material) {
  Primitive p;
  p.shape = Shape::capsule;
  p.centre_m = a_m;
  p.end_m = b_m;
  p.radius_m = radius_m;
  p.material = material;
  return p;
}

Primitive make_ellipsoid(const cv::Vec3d& centre_m, const cv::Matx33d& axes,
                         const cv::Vec3d& radii_m, int material) {
  Primitive p;
  p.shape = Shape::ellipsoid;
  p.centre_m = centre_m;
  p.axes = axes;
  p.half_extent_m = radii_m;
  p.material = material;
  return p;
}

Primitive make_box(const cv::Vec3d& centre_m, const cv::Matx33d& axes,
                   const cv::Vec3d& half_extent_m, int material) {
  Primitive p;
  p.shape = Shape::box;
  p.centre_m = centre_m;
  p.axes = axes;
  p.half_extent_m = half_extent_m;
  p.material = material;
  return p;
}

Primitive make_axis_box(const Box& box, int material) {
  Primitive p =
      make_box(box.centre_m(), cv::Matx33d::eye(), (box.max_m - box.min_m) * 0.5, material);
  p.axis_aligned = true;
  return p;
}

Primitive make_room(const Box& box, int first_material) {
  Primitive p = make_axis_box(box, first_material);
  p.shape = Shape::room;
  return p;
}

namespace {

double positive_or_miss(double t) { return t > 1e-9 ? t : kNoHit; }

double intersect_sphere(const cv::Vec3d& centre, double radius, const cv::Vec3d& origin,
                        const cv::Vec3d& direction) {
  const cv::Vec3d oc = origin - centre;
  const double b = oc.dot(direction);
  const double c = oc.dot(oc) - radius * radius;
  const double h = b * b - c;
  if (h < 0.0) return kNoHit;
  return positive_or_miss(-b - std::sqrt(h));
}

double intersect_capsule(const Primitive& p, const cv::Vec3d& origin, const cv::Vec3d& direction) {
  const cv::Vec3d ba = p.end_m - p.centre_m;
  const cv::Vec3d oa = origin - p.centre_m;
  const double baba = ba.dot(ba);
  const double bard = ba.dot(direction);
  const double baoa = ba.dot(oa);
  const double a = baba - bard * bard;
  if (a > 1e-12) {
    const double b = baba * direction.dot(oa) - baoa * bard;
    const double c = baba * oa.dot(oa) - baoa * baoa - p.radius_m * p.radius_m * baba;
    const double h = b * b - a * c;
    if (h < 0.0) return kNoHit;
    const double t = (-b - std::sqrt(h)) / a;
    const double y = baoa + t * bard;
    if (y > 0.0 && y < baba) return positive_or_miss(t);
  }
  // The side is missed or the ray runs along the axis: the nearer cap decides.
  const double t_start = intersect_sphere(p.centre_m, p.radius_m, origin, direction);
  const double t_end = intersect_sphere(p.end_m, p.radius_m, origin, direction);
  return std::min(t_start, t_end);
}

double intersect_ellipsoid(const Primitive& p, const cv::Vec3d& origin,
                           const cv::Vec3d& direction) {
  const cv::Vec3d o_local = p.axes * (origin - p.centre_m);
  const cv::Vec3d d_local = p.axes * direction;
  const cv::Vec3d o(o_local[0] / p.half_extent_m[0], o_local[1] / p.half_extent_m[1],
                    o_local[2] / p.half_extent_m[2]);
  const cv::Vec3d d(d_local[0] / p.half_extent_m[0], d_local[1] / p.half_extent_m[1],
                    d_local[2] / p.half_extent_m[2]);
  const double a = d.dot(d);
  const double b = o.dot(d);
  const double c = o.dot(o) - 1.0;
  const double h = b * b - a * c;
  if (h < 0.0) return kNoHit;
  return positive_or_miss((-b - std::sqrt(h)) / a);
}

// Slab test in the box frame; returns entry and exit distances.
void box_slabs(const Primitive& p, const cv::Vec3d& origin, const cv::Vec3d& direction,
               double& t_near, double& t_far, int& near_axis, int& far_axis) {
  const cv::Vec3d o = p.axis_aligned ? origin - p.centre_m : p.axes * (origin - p.centre_m);
  const cv::Vec3d d = p.axis_aligned ? direction : p.axes * direction;
  t_near = -kNoHit;
  t_far = kNoHit;
  near_axis = 0;
  far_axis = 0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(o[i]) > p.half_extent_m[i]) {
        t_near = kNoHit;
        return;
      }
      continue;
    }
    const double inv = 1.0 / d[i];
    double t0 = (-p.half_extent_m[i] - o[i]) * inv;
    double t1 = (p.half_extent_m[i] - o[i]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_near) {
      t_near = t0;
      near_axis = i;
    }
    if (t1 < t_far) {
      t_far = t1;
      far_axis = i;
    }
  }
}

// Entry and exit distances only, for the per-pixel hot loop; IEEE infinities handle rays parallel
// to a face.
void slab_distances(const Primitive& p, const cv::Vec3d& origin, const cv::Vec3d& direction,
                    double& t_near, double& t_far) {
  const cv::Vec3d o = p.axis_aligned ? origin - p.centre_m : p.axes * (origin - p.centre_m);
  const cv::Vec3d d = p.axis_aligned ? direction : p.axes * direction;
  t_near = -kNoHit;
  t_far = kNoHit;
  for (int i = 0; i < 3; ++i) {
    const double inv = 1.0 / d[i];
    const double t0 = (-p.half_extent_m[i] - o[i]) * inv;
    const double t1 = (p.half_extent_m[i] - o[i]) * inv;
    t_near = std::max(t_near, std::min(t0, t1));
    t_far = std::min(t_far, std::max(t0, t1));
  }
}

// The room surrounds the camera: the ray leaves through the nearest of three faces.
double room_exit_distance(const Primitive& p, const cv::Vec3d& origin, const cv::Vec3d& direction) {
  double t = kNoHit;
  for (int i = 0; i < 3; ++i) {
    if (direction[i] == 0.0) continue;
    const double face =
        p.centre_m[i] + (direction[i] > 0.0 ? p.half_extent_m[i] : -p.half_extent_m[i]);
    t = std::min(t, (face - origin[i]) / direction[i]);
  }
  return positive_or_miss(t);
}

}  // namespace

double intersect(const Primitive& p, const cv::Vec3d& origin, const cv::Vec3d& direction) {
  switch (p.shape) {
    case Shape::sphere:
      return intersect_sphere(p.centre_m, p.radius_m, origin, direction);
    case Shape::capsule:
      return intersect_capsule(p, origin, direction);
    case Shape::ellipsoid:
      return intersect_ellipsoid(p, origin, direction);
    case Shape::box: {
      double t_near, t_far;
      slab_distances(p, origin, direction, t_near, t_far);
      if (t_near > t_far || t_far <= 0.0) return kNoHit;
      return positive_or_miss(t_near);
    }
    case Shape::room:
      return room_exit_distance(p, origin, direction);
  }
  return kNoHit;
}

SurfacePoint surface_at(const Primitive& p, const cv::Vec3d& origin, const cv::Vec3d& direction,
                        double distance) {
  SurfacePoint s;
  s.position_m = origin + direction * distance;
  s.material = p.material;
  switch (p.shape) {
    case Shape::sphere:
      s.normal = cv::normalize(s.position_m - p.centre_m);
      break;
    case Shape::capsule: {
      const cv::Vec3d ba = p.end_m - p.centre_m;
      const double baba = std::max(ba.dot(ba), 1e-18);
      s.segment_u = std::clamp((s.position_m - p.centre_m).dot(ba) / baba, 0.0, 1.0);
      s.normal = cv::normalize(s.position_m - (p.centre_m + ba * s.segment_u));
      break;
    }
    case Shape::ellipsoid: {
      const cv::Vec3d local = p.axes * (s.position_m - p.centre_m);
      const cv::Vec3d gradient(local[0] / (p.half_extent_m[0] * p.half_extent_m[0]),
                               local[1] / (p.half_extent_m[1] * p.half_extent_m[1]),
                               local[2] / (p.half_extent_m[2] * p.half_extent_m[2]));
      s.normal = cv::normalize(p.axes.t() * gradient);
      break;
    }
    case Shape::box:
    case Shape::room: {
      double t_near, t_far;
      int near_axis, far_axis;
      box_slabs(p, origin, direction, t_near, t_far, near_axis, far_axis);
      const int axis = p.shape == Shape::box ? near_axis : far_axis;
      const cv::Vec3d local_direction = p.axes * direction;
      cv::Vec3d local_normal(0.0, 0.0, 0.0);
      local_normal[axis] = local_direction[axis] > 0.0 ? -1.0 : 1.0;
      s.normal = p.axes.t() * local_normal;
      if (p.shape == Shape::room) {
        s.material = p.material + 2 * axis + (local_direction[axis] > 0.0 ? 1 : 0);
      }
      break;
    }
  }
  if (s.normal.dot(direction) > 0.0) s.normal = -s.normal;
  return s;
}

Box world_bounds(const Primitive& p) {
  switch (p.shape) {
    case Shape::sphere: {
      const cv::Vec3d r(p.radius_m, p.radius_m, p.radius_m);
      return {p.centre_m - r, p.centre_m + r};
    }
    case Shape::capsule: {
      const cv::Vec3d r(p.radius_m, p.radius_m, p.radius_m);
      cv::Vec3d lo, hi;
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min(p.centre_m[i], p.end_m[i]) - r[i];
        hi[i] = std::max(p.centre_m[i], p.end_m[i]) + r[i];
      }
      return {lo, hi};
    }
    case Shape::ellipsoid:
    case Shape::box:
    case Shape::room: {
      // Extent of the rotated shape along each world axis.
      cv::Vec3d extent;
      for (int i = 0; i < 3; ++i) {
        double sum_sq = 0.0, sum_abs = 0.0;
        for (int j = 0; j < 3; ++j) {
          const double component = p.axes(j, i) * p.half_extent_m[j];
          sum_sq += component * component;
          sum_abs += std::abs(component);
        }
        extent[i] = p.shape == Shape::ellipsoid ? std::sqrt(sum_sq) : sum_abs;
      }
      return {p.centre_m - extent, p.centre_m + extent};
    }
  }
  return {p.centre_m, p.centre_m};
}

bool is_unbounded(const Primitive& p) { return p.shape == Shape::room; }

}  // namespace handgrid::sim
