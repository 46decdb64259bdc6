// What `handgrid cams` and the console print about the V4L2 cameras of this machine.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace handgrid::drivers {

struct CaptureNode {
  std::filesystem::path node;                       // /dev/videoN
  std::vector<std::filesystem::path> stable_names;  // /dev/v4l/by-id, by-path and /dev links
};

// Every /dev/videoN that captures video by streaming, in node order, with the links to it.
std::vector<CaptureNode> capture_nodes();

// Card, driver, bus, then every format with its sizes and rates, then every control with its
// range and value; lines indented by two spaces. Throws V4l2Error when the node cannot be opened.
std::string describe_capture_node(const std::filesystem::path& node);

}  // namespace handgrid::drivers
