// Parsing and printing of capture modes.
#include "drivers/camera/v4l2/capture_mode.hpp"

#include <linux/videodev2.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>

namespace handgrid::drivers {
namespace {

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) {
    text.remove_prefix(1);
  }
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) {
    text.remove_suffix(1);
  }
  return text;
}

}  // namespace

std::uint32_t fourcc_of(CaptureFormat format) {
  return format == CaptureFormat::mjpeg ? V4L2_PIX_FMT_MJPEG : V4L2_PIX_FMT_YUYV;
}

std::string capture_mode_text(const CaptureMode& mode) {
  std::ostringstream out;
  out << (mode.format == CaptureFormat::mjpeg ? "mjpeg " : "yuyv ") << mode.width << 'x'
      << mode.height << '@' << mode.fps;
  return out.str();
}

std::optional<CaptureMode> parse_capture_mode(std::string_view text) {
  text = trimmed(text);
  const auto space = text.find(' ');
  if (space == std::string_view::npos) return std::nullopt;
  std::string format(text.substr(0, space));
  std::transform(format.begin(), format.end(), format.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  CaptureMode mode;
  if (format == "yuyv") {
    mode.format = CaptureFormat::yuyv;
  } else if (format == "mjpeg" || format == "mjpg") {
    mode.format = CaptureFormat::mjpeg;
  } else {
    return std::nullopt;
  }
  const std::string rest(trimmed(text.substr(space + 1)));
  int consumed = 0;
  if (std::sscanf(rest.c_str(), "%dx%d@%lf%n", &mode.width, &mode.height, &mode.fps, &consumed) !=
          3 ||
      consumed != static_cast<int>(rest.size())) {
    return std::nullopt;
  }
  if (mode.width < 16 || mode.width > 8192 || mode.height < 16 || mode.height > 8192 ||
      mode.width % 2 != 0 || !(mode.fps >= 1 && mode.fps <= 1000)) {
    return std::nullopt;
  }
  return mode;
}

std::optional<std::vector<CaptureMode>> parse_capture_modes(std::string_view text) {
  std::vector<CaptureMode> modes;
  if (trimmed(text).empty()) return modes;
  while (true) {
    const auto comma = text.find(',');
    const auto mode = parse_capture_mode(text.substr(0, comma));
    if (!mode) return std::nullopt;
    modes.push_back(*mode);
    if (comma == std::string_view::npos) return modes;
    text.remove_prefix(comma + 1);
  }
}

}  // namespace handgrid::drivers
