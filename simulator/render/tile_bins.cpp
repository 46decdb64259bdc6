// Primitive-to-tile binning by normalised-coordinate bounds. Moving tiles mark what motion blur
// re-renders; soft shadows are left unblurred, the eye and the skin model cannot tell.
#include "simulator/render/tile_bins.hpp"

#include <algorithm>

namespace handgrid::sim {

namespace {

Box merge(const Box& a, const Box& b) {
  Box m;
  for (int i = 0; i < 3; ++i) {
    m.min_m[i] = std::min(a.min_m[i], b.min_m[i]);
    m.max_m[i] = std::max(a.max_m[i], b.max_m[i]);
  }
  return m;
}

Box caster_reach(const ShadowCaster& c, const Lighting& light) {
  const double pad = c.radius_m + light.key_angular_radius_rad * kShadowReachM;
  const cv::Vec3d r(pad, pad, pad);
  Box own;
  for (int i = 0; i < 3; ++i) {
    own.min_m[i] = std::min(c.a_m[i], c.b_m[i]) - r[i];
    own.max_m[i] = std::max(c.a_m[i], c.b_m[i]) + r[i];
  }
  const cv::Vec3d shift = -light.key_direction * kShadowReachM;
  return merge(own, {own.min_m + shift, own.max_m + shift});
}

}  // namespace

TileBins bin_scene(const SceneGeometry& scene, const CameraRays& rays, const Lighting& light,
                   bool with_shadows) {
  TileBins bins;
  bins.tile_primitives.resize(rays.tiles.size());
  bins.tile_moving.assign(rays.tiles.size(), 0);
  bins.primitive_bounds.reserve(scene.primitives.size());
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& p = scene.primitives[i];
    const NormalisedRect rect = is_unbounded(p) ? NormalisedRect{0, 0, 0, 0, true}
                                                : normalised_bounds(rays, world_bounds(p));
    bins.primitive_bounds.push_back(rect);
    for (std::size_t t = 0; t < rays.tiles.size(); ++t) {
      if (rays.tiles[t].overlaps(rect)) {
        bins.tile_primitives[t].push_back(static_cast<int>(i));
        if (p.moving) bins.tile_moving[t] = 1;
      }
    }
  }
  if (with_shadows) {
    for (const ShadowCaster& c : scene.shadow_casters)
      bins.casters.push_back({c, caster_reach(c, light)});
  }
  return bins;
}

}  // namespace handgrid::sim
