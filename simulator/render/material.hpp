// How a surface of the simulated scene looks and which label it carries in the label image.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

namespace handgrid::sim {

// Values of the label image (RenderedView::label).
enum class PixelLabel : std::uint8_t {
  background = 0,  // desk, walls, objects
  left_hand = 1,
  right_hand = 2,
  other_skin = 3,  // forearms, wrists below the cuff, neck
  clothing = 4,    // sleeves, shirt, trousers
};

// Selects the procedural albedo variation applied on top of the base colour.
enum class SurfaceKind : std::uint8_t { plain, laminate, wood, fabric, wall, skin, metal };

struct Material {
  cv::Vec3f albedo{0.5f, 0.5f, 0.5f};  // linear RGB reflectance
  SurfaceKind surface = SurfaceKind::plain;
  PixelLabel label = PixelLabel::background;
  float specular = 0.0f;  // Blinn-Phong weight of the key light's highlight
  float shininess = 16.0f;
  cv::Vec3d texture_origin_m{};  // texture moves with this point (hands: the palm centre)
  cv::Vec3d palm_normal{};       // skin facing this way is the lighter palm side; zero: none
  bool joint_creases = false;    // capsule ends darkened like knuckle creases
};

// sRGB component 0..255 to linear reflectance 0..1 and back.
float srgb_to_linear(double srgb_255);
double linear_to_srgb(double linear);
cv::Vec3f linear_rgb(const cv::Vec3d& srgb_255);

Material make_material(const cv::Vec3d& srgb_255, SurfaceKind surface,
                       PixelLabel label = PixelLabel::background, float specular = 0.0f);

}  // namespace handgrid::sim
