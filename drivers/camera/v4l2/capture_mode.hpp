// What a V4L2 camera is asked to stream: pixel format, size and rate, as written in the
// configuration ("mjpeg 640x480@30").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace handgrid::drivers {

enum class CaptureFormat { yuyv, mjpeg };

struct CaptureMode {
  CaptureFormat format = CaptureFormat::yuyv;
  int width = 640;
  int height = 480;
  double fps = 30;
  bool operator==(const CaptureMode&) const = default;
};

std::uint32_t fourcc_of(CaptureFormat format);
// "yuyv 640x480@30"; the same text parse_capture_mode reads.
std::string capture_mode_text(const CaptureMode& mode);
// Reads "FORMAT WIDTHxHEIGHT@FPS" (format yuyv or mjpeg, any case); nothing when malformed.
std::optional<CaptureMode> parse_capture_mode(std::string_view text);
// Reads a comma-separated list of modes; nothing when any is malformed. Empty text: no modes.
std::optional<std::vector<CaptureMode>> parse_capture_modes(std::string_view text);

}  // namespace handgrid::drivers
