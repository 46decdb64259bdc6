// Which primitives can appear in which screen tile of one camera, for one scene instant.
#pragma once

#include "simulator/render/camera_rays.hpp"
#include "simulator/render/lighting.hpp"
#include "simulator/render/scene_geometry.hpp"

#include <cstdint>
#include <vector>

namespace handgrid::sim {

// A shadow caster with the world region its shadow can fall into.
struct CasterReach {
  ShadowCaster caster;
  Box reach_m;
};

struct TileBins {
  std::vector<NormalisedRect> primitive_bounds;   // per primitive
  std::vector<std::vector<int>> tile_primitives;  // per tile: primitive indices
  std::vector<std::uint8_t> tile_moving;          // per tile: a moving primitive may show here
  std::vector<CasterReach> casters;
};

// Longest shadow drawn, metres along the light direction.
inline constexpr double kShadowReachM = 0.35;

TileBins bin_scene(const SceneGeometry& scene, const CameraRays& rays, const Lighting& light,
                   bool with_shadows);

}  // namespace handgrid::sim
