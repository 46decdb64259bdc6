// Table zones (cube vendor, bolt box, tower) as world-frame boxes, read from any YAML file with a
// `zones:` list: dataset.yaml, the daemon's configuration.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace handgrid::formats {

struct Zone {
  std::string name;
  cv::Vec3d min_m{};
  cv::Vec3d max_m{};
};

// Throws FormatError (with the YAML line) when the list is missing, a box has min > max, or a
// coordinate is not a number.
std::vector<Zone> read_zones(const std::filesystem::path& yaml_file);

}  // namespace handgrid::formats
