#include "daemon/console/cams_command.hpp"

#include <cstdio>
#include <memory>

namespace handgrid::daemon {
namespace {

// Frames counted at the previous `cams` (or when the command was made), for the rates.
struct RateSample {
  std::chrono::steady_clock::time_point at;
  std::vector<std::uint64_t> frames;
};

std::string rate_text(std::uint64_t frames, std::uint64_t before, double seconds) {
  if (seconds <= 0 || frames < before) return "-- fps";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f fps", static_cast<double>(frames - before) / seconds);
  return text;
}

}  // namespace

ConsoleCommand cams_command(std::function<std::vector<CameraReport>()> cameras,
                            std::function<PairingCounters()> counters,
                            std::function<std::chrono::steady_clock::time_point()> now) {
  auto previous = std::make_shared<RateSample>(RateSample{now(), {}});
  return {"cams", "cams",
          "each camera: device, state, mode or last error, frames, drops, rate since the last cams",
          false, [cameras, counters, now, previous](const std::vector<std::string>& args) {
            if (args.size() != 1) return ConsoleReply{"usage: cams\n", {}};
            const auto at = now();
            const double seconds = std::chrono::duration<double>(at - previous->at).count();
            const std::vector<CameraReport> reports = cameras();
            std::string text;
            std::vector<std::uint64_t> frames;
            for (std::size_t i = 0; i < reports.size(); ++i) {
              const drivers::CameraHealth& h = reports[i].health;
              const std::uint64_t before = i < previous->frames.size() ? previous->frames[i] : 0;
              text += "cam" + std::to_string(i) + " " + reports[i].name + ": " +
                      drivers::camera_state_name(h.state) + ", " + std::to_string(h.frames) +
                      " frames, " + rate_text(h.frames, before, seconds) + ", " +
                      std::to_string(h.dropped) + " dropped, " + std::to_string(h.reopen_attempts) +
                      " reopen attempts\n";
              if (!h.detail.empty()) {
                text += std::string(h.state == drivers::CameraState::streaming ? "  mode: "
                                                                               : "  last error: ") +
                        h.detail + "\n";
              }
              frames.push_back(h.frames);
            }
            const PairingCounters c = counters();
            text += "dropped by capture: " + std::to_string(c.capture_dropped) +
                    ", left unpaired: " + std::to_string(c.unpaired_dropped) + "\n";
            *previous = {at, std::move(frames)};
            return ConsoleReply{text, {}};
          }};
}

}  // namespace handgrid::daemon
