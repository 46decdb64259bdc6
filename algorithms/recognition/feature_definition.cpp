#include "algorithms/recognition/feature_definition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace handgrid::recognition {

bool ZoneBox::contains(const cv::Vec3d& p_m) const {
  for (int i = 0; i < 3; ++i) {
    if (p_m[i] < min_m[i] || p_m[i] > max_m[i]) return false;
  }
  return true;
}

double ZoneBox::signed_distance(const cv::Vec3d& p_m) const {
  double inside = std::numeric_limits<double>::infinity();
  double outside_sq = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double below = min_m[i] - p_m[i];
    const double above = p_m[i] - max_m[i];
    const double excess = std::max({below, above, 0.0});
    outside_sq += excess * excess;
    inside = std::min(inside, std::min(-below, -above));
  }
  return outside_sq > 0.0 ? -std::sqrt(outside_sq) : inside;
}

std::vector<std::string> FeatureDefinition::dimension_names() const {
  std::vector<std::string> names;
  for (const HandSide hand : kBothHands) {
    const std::string prefix = std::string(hand_side_name(hand)) + "_";
    for (const char* quantity : {"velocity", "acceleration", "jerk"}) {
      for (const char* axis : {"x", "y", "z"}) names.push_back(prefix + quantity + "_" + axis);
    }
    for (const std::string& z : zones(hand)) names.push_back(prefix + "in_" + z);
    if (zone_dwell) {
      for (const std::string& z : zones(hand)) names.push_back(prefix + "seconds_in_" + z);
    }
    if (zone_rise) {
      for (const std::string& z : zones(hand)) names.push_back(prefix + "rise_in_" + z);
    }
    if (stillness) names.push_back(prefix + "seconds_still");
  }
  return names;
}

FeatureDefinition default_feature_definition() {
  FeatureDefinition d;
  d.left_zones = {"bolt_box", "tower"};
  d.right_zones = {"cube_vendor", "bolt_box", "tower"};
  return d;
}

}  // namespace handgrid::recognition
