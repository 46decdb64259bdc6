// The three automatic/manual control pairs of UVC cameras (and vivid's gain pair).
#include "drivers/camera/v4l2/control_lock.hpp"

namespace handgrid::drivers {
namespace {

struct AutomaticPair {
  const char* what;
  std::uint32_t automatic;
  std::int64_t manual_mode;  // the automatic control's value that turns it off
  std::uint32_t manual;
  const char* unit;
};

constexpr AutomaticPair kPairs[] = {
    {"white balance", V4L2_CID_AUTO_WHITE_BALANCE, 0, V4L2_CID_WHITE_BALANCE_TEMPERATURE, " K"},
    {"exposure", V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_MANUAL, V4L2_CID_EXPOSURE_ABSOLUTE,
     " x 100 us"},
    {"gain", V4L2_CID_AUTOGAIN, 0, V4L2_CID_GAIN, ""},
};

}  // namespace

std::vector<std::string> lock_automatic_controls(V4l2Device& device) {
  std::vector<std::string> lines;
  for (const AutomaticPair& pair : kPairs) {
    const bool has_auto = device.has_control(pair.automatic);
    const bool has_manual = device.has_control(pair.manual);
    if (!has_auto && !has_manual) continue;
    try {
      // The manual control reads what the automatic loop chose; writing it back after turning
      // the loop off keeps the picture as it was.
      const std::int64_t settled = has_manual ? device.control(pair.manual) : 0;
      if (has_auto) device.set_control(pair.automatic, pair.manual_mode);
      if (has_manual) {
        device.set_control(pair.manual, settled);
        lines.push_back(std::string(has_auto ? "locked " : "fixed (no automatic mode) ") +
                        pair.what + " at " + std::to_string(device.control(pair.manual)) +
                        pair.unit);
      } else {
        lines.push_back(std::string("automatic ") + pair.what +
                        " off; the camera has no manual value to report");
      }
    } catch (const V4l2Error& e) {
      lines.push_back(std::string("could not lock ") + pair.what + ": " + e.what());
    }
  }
  if (lines.empty()) lines.push_back("no white balance, exposure or gain controls to lock");
  return lines;
}

}  // namespace handgrid::drivers
