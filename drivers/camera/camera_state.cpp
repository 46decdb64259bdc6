// Names of the camera states as the log and the console print them.
#include "drivers/camera/camera.hpp"

namespace handgrid::drivers {

const char* camera_state_name(CameraState state) {
  switch (state) {
    case CameraState::unknown:
      return "unknown";
    case CameraState::stopped:
      return "stopped";
    case CameraState::streaming:
      return "streaming";
    case CameraState::lost:
      return "lost";
    case CameraState::reopening:
      return "reopening";
  }
  return "unknown";
}

}  // namespace handgrid::drivers
