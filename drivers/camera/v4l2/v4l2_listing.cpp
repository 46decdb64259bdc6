// Enumerates capture nodes and formats their descriptions.
#include "drivers/camera/v4l2/v4l2_listing.hpp"

#include "drivers/camera/v4l2/v4l2_device.hpp"

#include <algorithm>
#include <regex>
#include <sstream>

namespace handgrid::drivers {
namespace {

void add_links_in(const std::filesystem::path& dir,
                  std::vector<std::pair<std::filesystem::path, std::filesystem::path>>& links) {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    if (!entry.is_symlink(error)) continue;
    const auto target = std::filesystem::canonical(entry.path(), error);
    if (!error) links.emplace_back(target, entry.path());
  }
}

const char* control_type_name(std::uint32_t type) {
  switch (type) {
    case V4L2_CTRL_TYPE_INTEGER:
      return "int";
    case V4L2_CTRL_TYPE_BOOLEAN:
      return "bool";
    case V4L2_CTRL_TYPE_MENU:
    case V4L2_CTRL_TYPE_INTEGER_MENU:
      return "menu";
    case V4L2_CTRL_TYPE_BUTTON:
      return "button";
    default:
      return "other";
  }
}

}  // namespace

std::vector<CaptureNode> capture_nodes() {
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> links;
  add_links_in("/dev/v4l/by-id", links);
  add_links_in("/dev/v4l/by-path", links);
  add_links_in("/dev", links);
  std::vector<std::pair<int, CaptureNode>> found;
  const std::regex video_node("video([0-9]+)");
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/dev", error)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (entry.is_symlink(error) || !std::regex_match(name, m, video_node)) continue;
    try {
      V4l2Device device(entry.path());
    } catch (const V4l2Error&) {
      continue;  // metadata nodes, output-only loopbacks and busy nodes are no cameras to list
    }
    CaptureNode node{entry.path(), {}};
    for (const auto& [target, link] : links) {
      if (target == entry.path()) node.stable_names.push_back(link);
    }
    std::sort(node.stable_names.begin(), node.stable_names.end());
    found.emplace_back(std::stoi(m[1]), std::move(node));
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<CaptureNode> nodes;
  for (auto& [number, node] : found) nodes.push_back(std::move(node));
  return nodes;
}

std::string describe_capture_node(const std::filesystem::path& node) {
  V4l2Device device(node);
  std::ostringstream out;
  out << "  card " << device.card() << ", driver " << device.driver() << ", bus "
      << device.bus_info() << "\n  formats:\n";
  for (const FormatDescription& format : device.formats()) {
    out << "    " << fourcc_text(format.fourcc) << " (" << format.description << ")\n";
    for (const FrameSizeRates& size : format.sizes) {
      out << "      " << size.width << "x" << size.height;
      if (!size.fps.empty()) {
        out << " @";
        for (double fps : size.fps) out << " " << fps;
        out << " fps";
      }
      out << "\n";
    }
  }
  out << "  controls:\n";
  for (const ControlDescription& c : device.controls()) {
    out << "    " << c.name << " (" << control_type_name(c.type) << ")";
    if (c.type != V4L2_CTRL_TYPE_BUTTON) {
      out << " " << c.minimum << ".." << c.maximum << " default " << c.default_value << " value "
          << c.value;
    }
    if (c.inactive) out << " [inactive]";
    out << "\n";
  }
  return out.str();
}

}  // namespace handgrid::drivers
