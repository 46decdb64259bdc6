// Hash-based value noise and the albedo variation of each surface kind.
#include "simulator/render/surface_texture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace handgrid::sim {

namespace {

float lattice(std::int32_t x, std::int32_t y, std::int32_t z) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^
                    static_cast<std::uint32_t>(y) * 0xd8163841u ^
                    static_cast<std::uint32_t>(z) * 0xcb1ab31fu;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  h *= 0x297a2d39u;
  h ^= h >> 15;
  return static_cast<float>(h & 0xFFFFFF) * (2.0f / 16777215.0f) - 1.0f;
}

float smooth(float t) { return t * t * (3.0f - 2.0f * t); }

}  // namespace

float value_noise(const cv::Vec3d& p) {
  const double fx = std::floor(p[0]), fy = std::floor(p[1]), fz = std::floor(p[2]);
  const auto x = static_cast<std::int32_t>(fx), y = static_cast<std::int32_t>(fy),
             z = static_cast<std::int32_t>(fz);
  const float u = smooth(static_cast<float>(p[0] - fx));
  const float v = smooth(static_cast<float>(p[1] - fy));
  const float w = smooth(static_cast<float>(p[2] - fz));
  auto mix = [](float a, float b, float t) { return a + (b - a) * t; };
  const float x00 = mix(lattice(x, y, z), lattice(x + 1, y, z), u);
  const float x10 = mix(lattice(x, y + 1, z), lattice(x + 1, y + 1, z), u);
  const float x01 = mix(lattice(x, y, z + 1), lattice(x + 1, y, z + 1), u);
  const float x11 = mix(lattice(x, y + 1, z + 1), lattice(x + 1, y + 1, z + 1), u);
  return mix(mix(x00, x10, v), mix(x01, x11, v), w);
}

float cell_noise(const cv::Vec3d& p) {
  return lattice(static_cast<std::int32_t>(std::floor(p[0])),
                 static_cast<std::int32_t>(std::floor(p[1])),
                 static_cast<std::int32_t>(std::floor(p[2])));
}

namespace {

cv::Vec3f skin_albedo(const Material& m, const SurfacePoint& s) {
  const cv::Vec3d q = s.position_m - m.texture_origin_m;
  const float blotch = value_noise(q * 70.0);
  const float pores = cell_noise(q * 500.0);
  const float redness = value_noise(q * 35.0 + cv::Vec3d(-9.0, 4.0, 11.0));
  float shade = 1.0f + 0.06f * blotch + 0.03f * pores;
  cv::Vec3f albedo = m.albedo * shade;
  albedo[0] *= 1.0f + 0.05f * redness;
  albedo[2] *= 1.0f - 0.04f * redness;
  // Palms and the palm side of the fingers are lighter and pinker than the back of the hand.
  const double palm_facing = s.normal.dot(m.palm_normal);
  if (palm_facing > 0.0) {
    const float w = static_cast<float>(std::min(1.0, palm_facing * 1.6)) * 0.35f;
    const cv::Vec3f lighter(std::min(1.0f, m.albedo[0] * 1.3f + 0.03f),
                            std::min(1.0f, m.albedo[1] * 1.32f + 0.015f),
                            std::min(1.0f, m.albedo[2] * 1.3f + 0.015f));
    albedo = albedo * (1.0f - w) + lighter * w;
  }
  if (m.joint_creases) {
    const double from_joint = std::min(s.segment_u, 1.0 - s.segment_u);
    const float crease = static_cast<float>(std::max(0.0, 1.0 - from_joint / 0.12));
    albedo *= 1.0f - 0.22f * crease * crease;
  }
  return albedo;
}

}  // namespace

cv::Vec3f surface_albedo(const Material& m, const SurfacePoint& s) {
  const cv::Vec3d& p = s.position_m;
  switch (m.surface) {
    case SurfaceKind::plain:
      return m.albedo * (1.0f + 0.025f * cell_noise(p * 400.0));
    case SurfaceKind::laminate:
      return m.albedo * (1.0f + 0.03f * value_noise(p * 9.0) + 0.03f * cell_noise(p * 400.0));
    case SurfaceKind::wood: {
      const double grain = std::sin((p[0] + p[1] * 0.3 + 0.004 * value_noise(p * 60.0)) * 700.0);
      return m.albedo * static_cast<float>(1.0 + 0.07 * grain + 0.03 * cell_noise(p * 400.0));
    }
    case SurfaceKind::fabric:
      return m.albedo * (1.0f + 0.06f * cell_noise(p * 500.0) + 0.12f * value_noise(p * 18.0));
    case SurfaceKind::wall:
      return m.albedo * (1.0f + 0.025f * value_noise(p * 2.5) + 0.015f * cell_noise(p * 150.0));
    case SurfaceKind::skin:
      return skin_albedo(m, s);
    case SurfaceKind::metal:
      return m.albedo * (1.0f + 0.08f * cell_noise(p * 600.0));
  }
  return m.albedo;
}

}  // namespace handgrid::sim
