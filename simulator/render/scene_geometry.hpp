// The primitives, materials and shadow casters of one rendered instant.
#pragma once

#include "simulator/render/material.hpp"
#include "simulator/render/primitives.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace handgrid::sim {

// A capsule standing in for an object that darkens the static scene below it (contact shadows).
struct ShadowCaster {
  cv::Vec3d a_m;
  cv::Vec3d b_m;
  double radius_m = 0.0;
};

struct SceneGeometry {
  std::vector<Material> materials;
  std::vector<Primitive> primitives;
  std::vector<ShadowCaster> shadow_casters;

  int add_material(const Material& material) {
    materials.push_back(material);
    return static_cast<int>(materials.size()) - 1;
  }
};

}  // namespace handgrid::sim
