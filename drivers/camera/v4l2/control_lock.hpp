// Locks a camera's automatic white balance, exposure and gain at the values they settled on:
// skin-colour segmentation assumes colours that do not drift once the tracker has started.
#pragma once

#include "drivers/camera/v4l2/v4l2_device.hpp"

#include <string>
#include <vector>

namespace handgrid::drivers {

// Turns each automatic control the device has off and writes back the manual value it had
// reached; returns one line per control saying what was locked at which value, or why not.
std::vector<std::string> lock_automatic_controls(V4l2Device& device);

}  // namespace handgrid::drivers
