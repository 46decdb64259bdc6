// handgrid cams: what each V4L2 camera of this machine offers (formats, sizes, rates, controls),
// for choosing the cameras.v4l2 settings and checking the controls a lock would turn off.
#include "base/command_line.hpp"
#include "cli/subcommand.hpp"
#include "drivers/camera/v4l2/v4l2_device.hpp"
#include "drivers/camera/v4l2/v4l2_listing.hpp"

#include <iostream>

namespace handgrid::cli {

int run_cams(const Arguments& args) {
  CommandLine cli("handgrid cams",
                  "Lists every V4L2 capture camera (/dev/videoN) with its stable names\n"
                  "(/dev/v4l/by-id, /dev/v4l/by-path, udev links), then its formats with sizes\n"
                  "and frame rates, and its controls with range and current value. With DEVICE,\n"
                  "only that camera. A camera another program streams from is listed too.");
  cli.positional("DEVICE", "only this camera's node or stable name", false);
  if (!cli.parse(args)) return 0;

  std::vector<drivers::CaptureNode> nodes;
  if (cli.has("DEVICE")) {
    nodes.push_back({cli.get("DEVICE"), {}});
  } else {
    nodes = drivers::capture_nodes();
    if (nodes.empty()) {
      std::cout << "handgrid cams: no V4L2 capture camera found (is a camera plugged in, and may "
                   "this user open /dev/video*? the video group can)\n";
      return 0;
    }
  }
  for (const auto& node : nodes) {
    std::cout << node.node.string();
    for (const auto& name : node.stable_names) std::cout << "  " << name.string();
    std::cout << "\n";
    try {
      std::cout << drivers::describe_capture_node(node.node);
    } catch (const drivers::V4l2Error& e) {
      std::cerr << "handgrid cams: " << e.what() << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace handgrid::cli
