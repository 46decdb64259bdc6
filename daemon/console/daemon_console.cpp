#include "daemon/console/daemon_console.hpp"

#include "daemon/console/calibrate_command.hpp"
#include "daemon/console/console_session.hpp"
#include "daemon/console/selftest_command.hpp"
#include "daemon/health/health_monitor.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace handgrid::daemon {
namespace {

std::string format(const char* pattern, double a, double b, double c) {
  char text[96];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

std::string hand_line(const char* name, const drivers::HandState& hand) {
  if (!hand.valid) return std::string(name) + ": not tracked\n";
  return std::string(name) + ": " +
         format("%6.3f %6.3f %6.3f m", hand.position_m[0], hand.position_m[1], hand.position_m[2]) +
         "  v " +
         format("%6.2f %6.2f %6.2f m/s\n", hand.velocity_m_s[0], hand.velocity_m_s[1],
                hand.velocity_m_s[2]);
}

std::string action_line(const char* name, const drivers::HandState& hand) {
  if (!hand.action_decided) return std::string(name) + ": no decision yet\n";
  char confidence[32];
  std::snprintf(confidence, sizeof confidence, "%.2f", hand.action_confidence);
  return std::string(name) + ": " + std::string(action_name(hand.action)) + " (confidence " +
         confidence + "), " + std::to_string(hand.steps_completed) + " steps, last " +
         std::string(action_name(hand.last_step)) + "\n";
}

std::string fault_names(std::uint16_t bits) {
  static const char* const names[] = {"camera_lost",       "camera_degraded", "tracking_stalled",
                                      "heartbeat_lost",    "output",          "recognition_off",
                                      "tracking_disabled", "config"};
  std::string text;
  for (int i = 0; i < 8; ++i) {
    if ((bits & (1u << i)) != 0) text += std::string(text.empty() ? "" : ", ") + names[i];
  }
  return text.empty() ? "none" : text;
}

ConsoleReply text(std::string t) { return ConsoleReply{std::move(t), {}}; }

}  // namespace

void add_daemon_commands(CommandInterpreter& interpreter, const DaemonConfig& config,
                         std::function<OutputsRunner::Report()> report,
                         std::chrono::steady_clock::time_point started) {
  interpreter.add(
      {"version", "version", "the daemon's version", false,
       [](const std::vector<std::string>&) { return text("handgridd " HANDGRID_VERSION "\n"); }});
  interpreter.add(
      {"status", "status", "state, reason bits, frame rate, tracker time, uptime", false,
       [report, started](const std::vector<std::string>&) {
         const auto r = report();
         const auto uptime_s = std::chrono::duration_cast<std::chrono::seconds>(
                                   std::chrono::steady_clock::now() - started)
                                   .count();
         char line[160];
         std::snprintf(line, sizeof line,
                       "pairs %llu, %.1f fps, tracker %.2f ms per pair, uptime %lld s\n",
                       static_cast<unsigned long long>(r.snapshot.pairs_processed), r.snapshot.fps,
                       r.snapshot.track_us * 1e-3, static_cast<long long>(uptime_s));
         return text("state: " + std::string(health_name(r.state.health)) +
                     "\nfaults: " + fault_names(r.state.fault_bits) + "\ntracking " +
                     (r.state.tracking_enabled ? "enabled" : "disabled by the controller") + "\n" +
                     line);
       }});
  interpreter.add({"hands", "hands", "live hand positions, one line per update until a key", false,
                   [report](const std::vector<std::string>&) {
                     ConsoleReply reply;
                     auto last = std::make_shared<std::uint32_t>(0);
                     reply.stream = [report, last] {
                       const auto r = report();
                       if (r.state.frame_counter == *last) return std::string();
                       *last = r.state.frame_counter;
                       return hand_line("left ", r.state.left) + hand_line("right", r.state.right);
                     };
                     return reply;
                   }});
  interpreter.add({"actions", "actions", "each hand's current action and step counter", false,
                   [report](const std::vector<std::string>&) {
                     const auto r = report();
                     return text(action_line("left ", r.state.left) +
                                 action_line("right", r.state.right));
                   }});
  interpreter.add(
      {"cams", "cams", "frames dropped by capture and left unpaired", false,
       [report, &config](const std::vector<std::string>&) {
         const auto r = report();
         return text(
             "backend: " +
             std::string(config.camera_backend == CameraBackend::replay ? "replay" : "live") +
             "\ndropped by capture: " + std::to_string(r.snapshot.capture_dropped) +
             "\nleft unpaired: " + std::to_string(r.snapshot.unpaired_dropped) + "\n");
       }});
  interpreter.add({"outputs", "outputs", "Modbus, CAN and lights: counters and state", false,
                   [report](const std::vector<std::string>&) { return text(report().outputs); }});
  interpreter.add({"config", "config show|check",
                   "print the configuration file, or validate it again", false,
                   [&config](const std::vector<std::string>& args) {
                     if (args.size() != 2 || (args[1] != "show" && args[1] != "check")) {
                       return text("usage: config show|check\n");
                     }
                     if (config.source.empty())
                       return text("running on the embedded default (no file)\n");
                     if (args[1] == "show") {
                       std::ifstream in(config.source);
                       std::stringstream body;
                       body << in.rdbuf();
                       return text("# " + config.source.string() + "\n" + body.str());
                     }
                     try {
                       load_config(config.source);
                       return text(config.source.string() + " is valid\n");
                     } catch (const ConfigError& e) {
                       return text(std::string(e.what()) + "\n");
                     }
                   }});
}

DaemonConsole::DaemonConsole(const DaemonConfig& config, const OutputsRunner& outputs,
                             std::shared_ptr<FrameTap> frames)
    : config_(config), interpreter_(config.console_pin) {
  add_daemon_commands(
      interpreter_, config_, [&outputs] { return outputs.report(); },
      std::chrono::steady_clock::now());
  add_calibrate_command(interpreter_, {frames, calibration_file_of(config_), {}, {}});
  add_selftest_command(interpreter_, config_, {frames, calibration_file_of(config_), {}});
}

DaemonConsole::~DaemonConsole() { stop(); }

void DaemonConsole::start() {
  if (config_.console_device.empty()) return;
  thread_ = std::thread([this] { run(); });
}

void DaemonConsole::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void DaemonConsole::run() {
  const std::string banner = "handgridd " HANDGRID_VERSION " console; `help` lists the commands\n";
  bool reported = false;
  while (!stop_) {
    int fd = -1;
    bool owned = false;
    if (config_.console_device == "stdin") {
      fd = STDIN_FILENO;
      make_terminal_raw(fd);
    } else {
      try {
        fd = open_serial_console(config_.console_device, config_.console_baud);
        owned = true;
        reported = false;
      } catch (const std::exception& e) {
        if (!reported) std::fprintf(stderr, "handgridd: %s; retrying every 2 s\n", e.what());
        reported = true;
      }
    }
    if (fd >= 0) {
      ConsoleSession session(fd, interpreter_, banner);
      const bool hung_up = session.serve(stop_);
      if (owned) ::close(fd);
      if (hung_up && !owned) return;  // stdin closed: nothing to reopen
    }
    for (int i = 0; i < 20 && !stop_; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

}  // namespace handgrid::daemon
