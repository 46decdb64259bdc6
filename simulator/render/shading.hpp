// Lambert and ambient shading with a Blinn-Phong highlight and soft contact shadows.
#pragma once

#include "simulator/render/lighting.hpp"
#include "simulator/render/primitives.hpp"
#include "simulator/render/scene_geometry.hpp"
#include "simulator/render/tile_bins.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace handgrid::sim {

// Fraction of the key light reaching a point (1 lit, 0 fully shadowed) past the casters' capsules,
// with a penumbra growing with the distance to the caster.
float key_light_visibility(const cv::Vec3d& point_m, const Lighting& light,
                           const std::vector<CasterReach>& casters);

// Linear RGB radiance leaving the surface toward the camera.
cv::Vec3f shade_surface(const SceneGeometry& scene, const Primitive& primitive,
                        const SurfacePoint& surface, const cv::Vec3d& ray_direction,
                        const Lighting& light, const std::vector<CasterReach>& casters);

}  // namespace handgrid::sim
