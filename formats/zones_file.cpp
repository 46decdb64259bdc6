// Zones are read from any YAML file with a top-level `zones:` list, so the daemon configuration
// and dataset.yaml share one definition.
#include "formats/zones_file.hpp"

#include "formats/format_error.hpp"
#include "formats/number_text.hpp"
#include "formats/yaml_fields.hpp"

#include <algorithm>
#include <array>

namespace handgrid::formats {
namespace {

constexpr std::string_view kZonesExpected =
    "a top-level zones: list of {name, min: [x, y, z], max: [x, y, z]}";
constexpr std::string_view kCornerExpected = "[x, y, z] in metres";
constexpr std::array<char, 3> kAxisNames = {'x', 'y', 'z'};

cv::Vec3d read_corner_m(const YamlMap& zone, const std::string& key) {
  const YAML::Node corner = zone.required(key, kCornerExpected);
  if (!corner.IsSequence() || corner.size() != 3) {
    zone.fail(corner, key + " is not a list of three numbers (expected " +
                          std::string(kCornerExpected) + ")");
  }
  cv::Vec3d corner_m;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    corner_m[static_cast<int>(axis)] =
        yaml_finite_number(corner[axis], key + " " + kAxisNames[axis], zone.file(), "metres");
  }
  return corner_m;
}

Zone read_zone(const YAML::Node& node, const std::filesystem::path& file) {
  const YamlMap map(node, file, "zone", "{name, min: [x, y, z], max: [x, y, z]}");
  Zone zone;
  zone.name = map.text("name", "a zone name");
  zone.min_m = read_corner_m(map, "min");
  zone.max_m = read_corner_m(map, "max");
  for (int axis = 0; axis < 3; ++axis) {
    if (zone.min_m[axis] > zone.max_m[axis]) {
      const char name = kAxisNames[static_cast<std::size_t>(axis)];
      map.fail(node, "zone " + zone.name + " has min " + name + " " +
                         format_shortest(zone.min_m[axis]) + " above max " + name + " " +
                         format_shortest(zone.max_m[axis]) +
                         " (expected min <= max on every axis)");
    }
  }
  return zone;
}

}  // namespace

std::vector<Zone> read_zones(const std::filesystem::path& yaml_file) {
  const YamlMap root = YamlMap::load(yaml_file, kZonesExpected);
  const YAML::Node list = root.required("zones", kZonesExpected);
  if (!list.IsSequence()) {
    root.fail(list, "zones is not a list (expected " + std::string(kZonesExpected) + ")");
  }
  std::vector<Zone> zones;
  for (const YAML::Node& node : list) {
    Zone zone = read_zone(node, yaml_file);
    const bool duplicate = std::any_of(zones.begin(), zones.end(),
                                       [&](const Zone& other) { return other.name == zone.name; });
    if (duplicate) {
      root.fail(node, "zone " + zone.name + " appears twice (expected unique zone names)");
    }
    zones.push_back(std::move(zone));
  }
  return zones;
}

}  // namespace handgrid::formats
