// Light levels calibrated so the laminate desk lands near 190 DN, like an auto-exposed webcam.
#include "simulator/render/lighting.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::sim {

Lighting lighting_at(std::int64_t t_us, const RenderOptions& options) {
  constexpr double kTwoPi = 6.283185307179586;
  const double t_s = static_cast<double>(t_us) * 1e-6;
  const double phase = static_cast<double>(options.seed % 1000) * 0.7;
  const double period = std::max(options.lighting_period_s, 1.0);
  const double intensity = 1.0 + options.lighting_drift * std::sin(kTwoPi * t_s / period + phase);
  const double warmth =
      0.7 * options.lighting_drift * std::sin(kTwoPi * t_s / (1.43 * period) + 2.1 * phase);
  const auto tint = [&](double r, double g, double b, double scale) {
    return cv::Vec3f(static_cast<float>(r * scale * (1.0 + warmth)), static_cast<float>(g * scale),
                     static_cast<float>(b * scale * (1.0 - warmth)));
  };
  Lighting light;
  light.key_direction = cv::normalize(cv::Vec3d(0.25, 0.35, 1.0));
  light.key_rgb = tint(1.0, 0.97, 0.92, 0.72 * intensity);
  light.fill_direction = cv::normalize(cv::Vec3d(-0.6, -0.5, 0.5));
  light.fill_rgb = tint(0.9, 0.93, 1.0, 0.2 * intensity);
  light.ambient_rgb = tint(0.95, 0.96, 1.0, 0.33 * intensity);
  return light;
}

}  // namespace handgrid::sim
