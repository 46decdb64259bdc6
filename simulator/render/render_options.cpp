// Skin tone presets and per-recording worker appearance.
#include "simulator/render/render_options.hpp"

#include <random>

namespace handgrid::sim {

cv::Vec3d skin_albedo_srgb(SkinTone tone) {
  switch (tone) {
    case SkinTone::type_i:
      return {236, 204, 184};
    case SkinTone::type_ii:
      return {224, 180, 150};
    case SkinTone::type_iii:
      return {198, 150, 110};
    case SkinTone::type_iv:
      return {160, 110, 75};
    case SkinTone::type_v:
      return {115, 75, 50};
    case SkinTone::type_vi:
      return {75, 50, 35};
  }
  return {198, 150, 110};
}

std::string_view skin_tone_name(SkinTone tone) {
  constexpr std::array<std::string_view, 6> names = {"I", "II", "III", "IV", "V", "VI"};
  return names[static_cast<std::size_t>(tone)];
}

RenderOptions render_options_for_recording(std::uint64_t seed) {
  // Shirts people wear to work: none skin-coloured, some close to the wall or desk colours.
  static const std::array<cv::Vec3d, 7> kShirts = {{
      {62, 86, 128},    // mid blue
      {40, 42, 48},     // black
      {128, 130, 134},  // grey
      {210, 212, 215},  // white
      {52, 84, 60},     // dark green
      {110, 36, 44},    // maroon
      {30, 48, 92},     // navy
  }};
  std::mt19937_64 random(seed * 0x9E3779B97F4A7C15ull + 17);
  RenderOptions options;
  options.seed = seed;
  options.skin_tone = kAllSkinTones[random() % kAllSkinTones.size()];
  options.shirt_srgb = kShirts[random() % kShirts.size()];
  options.sleeves = random() % 5 == 0 ? SleeveLength::short_sleeves : SleeveLength::long_sleeves;
  options.sleeve_gap_m = 0.03 + 0.01 * static_cast<double>(random() % 7);
  return options;
}

}  // namespace handgrid::sim
