// Appearance and sensor settings of the simulated cameras and worker.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <string_view>

namespace handgrid::sim {

// Fitzpatrick skin types I (lightest) to VI (darkest) as diffuse sRGB albedos.
enum class SkinTone { type_i, type_ii, type_iii, type_iv, type_v, type_vi };

inline constexpr std::array<SkinTone, 6> kAllSkinTones = {
    SkinTone::type_i,  SkinTone::type_ii, SkinTone::type_iii,
    SkinTone::type_iv, SkinTone::type_v,  SkinTone::type_vi,
};

cv::Vec3d skin_albedo_srgb(SkinTone tone);  // R, G, B in 0..255
std::string_view skin_tone_name(SkinTone tone);

enum class SleeveLength { long_sleeves, short_sleeves };

struct RenderOptions {
  SkinTone skin_tone = SkinTone::type_iii;
  cv::Vec3d shirt_srgb{62.0, 86.0, 128.0};  // R, G, B
  cv::Vec3d trousers_srgb{40.0, 44.0, 56.0};
  SleeveLength sleeves = SleeveLength::long_sleeves;
  double sleeve_gap_m = 0.06;  // bare skin between the wrist and the cuff of a long sleeve

  bool contact_shadows = true;
  // Relative amplitude of the slow sinusoidal drift of light intensity and colour temperature.
  double lighting_drift = 0.03;
  double lighting_period_s = 37.0;

  // Motion blur averages renders at the frame time and +-exposure/2 when a previous frame is given.
  bool motion_blur = true;
  double exposure_s = 0.008;

  double optical_blur_sigma_px = 0.7;  // lens and demosaicing softness
  double vignetting = 0.18;            // relative darkening in the image corners
  double read_noise_dn = 2.5;          // Gaussian read noise, 8-bit digital numbers
  double shot_noise_gain_dn = 0.05;    // shot-noise variance per DN of signal

  std::uint64_t seed = 1;  // noise and lighting phase; the same seed renders the same images
};

// A worker as one recording would show them: skin tone, shirt colour and sleeve length drawn
// from the seed, so a set of recordings covers the range of people.
RenderOptions render_options_for_recording(std::uint64_t seed);

}  // namespace handgrid::sim
