// frames.csv of a recording: capture time of every frame pair (formats.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace handgrid::formats {

struct FrameStamp {
  std::int64_t frame = 0;
  std::int64_t t_us = 0;
};

// Frames must be numbered 0, 1, 2, ... and t_us must increase from row to row.
std::vector<FrameStamp> read_frames(const std::filesystem::path& file);
void write_frames(const std::filesystem::path& file, const std::vector<FrameStamp>& frames);

// The header and one row of frames.csv without line end, for writers that stream rows.
std::string frames_csv_header();
std::string frames_csv_line(const FrameStamp& stamp);

}  // namespace handgrid::formats
