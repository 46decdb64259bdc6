// sRGB transfer function and material construction.
#include "simulator/render/material.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::sim {

float srgb_to_linear(double srgb_255) {
  const double c = std::clamp(srgb_255 / 255.0, 0.0, 1.0);
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

double linear_to_srgb(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  return 255.0 * (c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055);
}

cv::Vec3f linear_rgb(const cv::Vec3d& srgb_255) {
  return {srgb_to_linear(srgb_255[0]), srgb_to_linear(srgb_255[1]), srgb_to_linear(srgb_255[2])};
}

Material make_material(const cv::Vec3d& srgb_255, SurfaceKind surface, PixelLabel label,
                       float specular) {
  Material m;
  m.albedo = linear_rgb(srgb_255);
  m.surface = surface;
  m.label = label;
  m.specular = specular;
  return m;
}

}  // namespace handgrid::sim
