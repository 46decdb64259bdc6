// Shading in linear light; only the static scene receives contact shadows, which keeps moving
// parts from shadowing themselves through their coarse caster capsules.
#include "simulator/render/shading.hpp"

#include "simulator/render/surface_texture.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::sim {

namespace {

bool inside(const Box& box, const cv::Vec3d& p) {
  return p[0] >= box.min_m[0] && p[0] <= box.max_m[0] && p[1] >= box.min_m[1] &&
         p[1] <= box.max_m[1] && p[2] >= box.min_m[2] && p[2] <= box.max_m[2];
}

// Closest points of segments p + s*d (s in [0, s_max], |d| = 1) and a + u*(b - a) (u in [0, 1]).
void closest_points(const cv::Vec3d& p, const cv::Vec3d& d, double s_max, const cv::Vec3d& a,
                    const cv::Vec3d& b, double& s, double& distance) {
  const cv::Vec3d e = b - a;
  const cv::Vec3d r = p - a;
  const double ee = e.dot(e);
  const double de = d.dot(e);
  const double dr = d.dot(r);
  const double er = e.dot(r);
  double u;
  if (ee < 1e-12) {
    u = 0.0;
    s = std::clamp(-dr, 0.0, s_max);
  } else {
    const double denom = ee - de * de;
    s = denom > 1e-12 ? std::clamp((de * er - dr * ee) / denom, 0.0, s_max) : 0.0;
    u = (s * de + er) / ee;
    if (u < 0.0) {
      u = 0.0;
      s = std::clamp(-dr, 0.0, s_max);
    } else if (u > 1.0) {
      u = 1.0;
      s = std::clamp(de - dr, 0.0, s_max);
    }
  }
  distance = cv::norm(p + d * s - (a + e * u));
}

}  // namespace

float key_light_visibility(const cv::Vec3d& point_m, const Lighting& light,
                           const std::vector<CasterReach>& casters) {
  float visibility = 1.0f;
  for (const CasterReach& reach : casters) {
    if (!inside(reach.reach_m, point_m)) continue;
    const ShadowCaster& c = reach.caster;
    double s, distance;
    closest_points(point_m, light.key_direction, kShadowReachM, c.a_m, c.b_m, s, distance);
    // A point on or in the caster itself is its own surface, not something it shadows.
    if (s < 1e-3 || distance < 1e-9) continue;
    const double penumbra = light.key_angular_radius_rad * s + 0.002;
    const double x = std::clamp((c.radius_m + penumbra - distance) / (2.0 * penumbra), 0.0, 1.0);
    const double occlusion = x * x * (3.0 - 2.0 * x);
    visibility *= static_cast<float>(1.0 - 0.85 * occlusion);
  }
  return visibility;
}

cv::Vec3f shade_surface(const SceneGeometry& scene, const Primitive& primitive,
                        const SurfacePoint& surface, const cv::Vec3d& ray_direction,
                        const Lighting& light, const std::vector<CasterReach>& casters) {
  const Material& material = scene.materials[static_cast<std::size_t>(surface.material)];
  const cv::Vec3f albedo = surface_albedo(material, surface);
  const cv::Vec3d& n = surface.normal;

  double key = std::max(0.0, n.dot(light.key_direction));
  float visibility = 1.0f;
  if (!primitive.moving && !casters.empty() && key > 0.0) {
    visibility = key_light_visibility(surface.position_m, light, casters);
  }
  const float fill = static_cast<float>(std::max(0.0, n.dot(light.fill_direction)));
  // Light bounced off the ceiling and walls reaches upward-facing surfaces more.
  const float sky = static_cast<float>(0.78 + 0.22 * n[2]);
  const float key_lit = static_cast<float>(key) * visibility;
  cv::Vec3f radiance;
  for (int c = 0; c < 3; ++c) {
    radiance[c] = albedo[c] * (light.ambient_rgb[c] * sky + light.key_rgb[c] * key_lit +
                               light.fill_rgb[c] * fill);
  }
  if (material.specular > 0.0f && key_lit > 0.0f) {
    const cv::Vec3d half = cv::normalize(light.key_direction - ray_direction);
    const double highlight = std::pow(std::max(0.0, n.dot(half)), material.shininess);
    const float weight = material.specular * static_cast<float>(highlight) * visibility;
    radiance += light.key_rgb * weight;
  }
  return radiance;
}

}  // namespace handgrid::sim
