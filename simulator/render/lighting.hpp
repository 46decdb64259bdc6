// The workbench lights at one instant: a ceiling key light, a fill light and ambient light.
#pragma once

#include "simulator/render/render_options.hpp"

#include <opencv2/core.hpp>

#include <cstdint>

namespace handgrid::sim {

struct Lighting {
  cv::Vec3d key_direction;  // unit, toward the light
  cv::Vec3f key_rgb;
  double key_angular_radius_rad = 0.12;  // size of the lamp: penumbra width of contact shadows
  cv::Vec3d fill_direction;
  cv::Vec3f fill_rgb;
  cv::Vec3f ambient_rgb;
};

// Slow sinusoidal drift of intensity and colour temperature, phased by the seed.
Lighting lighting_at(std::int64_t t_us, const RenderOptions& options);

}  // namespace handgrid::sim
