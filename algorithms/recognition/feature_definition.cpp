#include "algorithms/recognition/feature_definition.hpp"

namespace handgrid::recognition {

bool ZoneBox::contains(const cv::Vec3d& p_m) const {
  for (int i = 0; i < 3; ++i) {
    if (p_m[i] < min_m[i] || p_m[i] > max_m[i]) return false;
  }
  return true;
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
