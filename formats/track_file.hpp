// track.csv: filtered hand positions written by `handgrid track` and the daemon (formats.md).
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace handgrid::formats {

struct TrackRow {
  std::int64_t frame = 0;
  std::int64_t t_us = 0;
  bool left_valid = false;
  cv::Vec3d left_m{};
  bool right_valid = false;
  cv::Vec3d right_m{};
};

// Trailing columns beyond the ten of formats.md are accepted and ignored.
std::vector<TrackRow> read_track(const std::filesystem::path& file);
void write_track(const std::filesystem::path& file, const std::vector<TrackRow>& rows);

}  // namespace handgrid::formats
