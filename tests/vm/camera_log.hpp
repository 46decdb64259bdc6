// What a camera back end logged during a VM test: each line also goes to stderr at once, so the
// case's log has it even if the case hangs.
#pragma once

#include "drivers/camera/v4l2/v4l2_camera.hpp"

#include <iostream>
#include <string>
#include <vector>

namespace handgrid::vm {

struct CameraLogLines {
  std::vector<std::string> lines;
  drivers::CameraLog sink() {
    return [this](const std::string& line) {
      std::cerr << "camera log: " << line << std::endl;
      lines.push_back(line);
    };
  }
  bool contains(const std::string& text) const {
    for (const auto& line : lines) {
      if (line.find(text) != std::string::npos) return true;
    }
    return false;
  }
};

}  // namespace handgrid::vm
