#include "daemon/console/daemon_console.hpp"

#include "daemon/console/calibrate_command.hpp"
#include "daemon/console/console_session.hpp"
#include "daemon/console/grid_command.hpp"
#include "daemon/console/selftest_command.hpp"
#include "daemon/health/health_monitor.hpp"
#include "daemon/log/daemon_log.hpp"

#include <unistd.h>

#include <cstdio>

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
         format("%6.2f %6.2f %6.2f m/s", hand.velocity_m_s[0], hand.velocity_m_s[1],
                hand.velocity_m_s[2]) +
         (hand.one_camera ? "  (one camera: depth held, not measured)\n" : "\n");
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

ConsoleReply config_command(CommandInterpreter& interpreter, LiveConfig& live,
                            const std::vector<std::string>& args) {
  const std::string sub = args.size() > 1 ? args[1] : "";
  const DaemonConfig& started = live.started();
  if (sub == "show" && args.size() == 2) {
    if (started.source.empty()) return text("running on the embedded default (no file)\n");
    return text("# " + started.source.string() + "\n" + read_text_file(started.source));
  }
  if (sub == "check" && args.size() == 2) {
    if (started.source.empty()) return text("running on the embedded default (no file)\n");
    try {
      load_config(started.source);
      return text(started.source.string() + " is valid\n");
    } catch (const ConfigError& e) {
      return text(std::string(e.what()) + "\n");
    }
  }
  if (sub == "get" && args.size() == 3) {
    const auto applied = live.applied();
    const auto value = config_value(*applied, args[2]);
    if (!value) return text("config get: no key '" + args[2] + "' (see docs/config.md)\n");
    const auto running = config_value(started, args[2]);
    std::string line =
        args[2] + ": " + *value + (applied->values.count(args[2]) == 0 ? " (default)" : "") + "\n";
    for (const auto& [key, change] : changed_keys(started, *applied)) {
      if (key == args[2] && change == KeyChange::restart) {
        line += "  running with " + *running + " until a restart\n";
      }
    }
    return text(line);
  }
  if ((sub == "set" && args.size() >= 4) || (sub == "save" && args.size() == 2)) {
    if (!interpreter.unlocked()) return text("config " + sub + ": locked; `unlock PIN` first\n");
    if (sub == "save") {
      try {
        return text(live.save() + "\n");
      } catch (const ConfigError& e) {
        return text("config save: not saved, the values are invalid:\n" + std::string(e.what()) +
                    "\n");
      }
    }
    std::string value = args[3];
    for (std::size_t i = 4; i < args.size(); ++i) value += " " + args[i];
    const std::string edited = yaml_with_value(live.editable_text(), args[2], value);
    try {
      DaemonConfig next = parse_config(edited, started.source);
      return text(live.accept_unsaved(std::move(next), edited) + "\n");
    } catch (const ConfigError& e) {
      return text("config set: refused, nothing changed:\n" + std::string(e.what()) + "\n");
    }
  }
  return text(
      "usage: config show | check | get KEY | set KEY VALUE | save\n"
      "  set and save need `unlock PIN`; set applies like a reload, save writes the file\n");
}

}  // namespace

void add_daemon_commands(CommandInterpreter& interpreter, const ConsoleContext& context) {
  const auto report = context.report;
  const auto started = context.started;
  LiveConfig* live = context.config;
  interpreter.add(
      {"version", "version", "the daemon's version", false,
       [](const std::vector<std::string>&) { return text("handgridd " HANDGRID_VERSION "\n"); }});
  interpreter.add(
      {"status", "status",
       "state and reason, fault bits, frame rate, uptime, time per stage, config", false,
       [report, started, live](const std::vector<std::string>&) {
         const auto r = report();
         const auto uptime_s = std::chrono::duration_cast<std::chrono::seconds>(
                                   std::chrono::steady_clock::now() - started)
                                   .count();
         char line[240];
         std::snprintf(line, sizeof line,
                       "pairs %llu, %.1f fps, uptime %lld s\n"
                       "per pair: tracker %.2f ms, recogniser %.2f ms, whole loop %.2f ms\n",
                       static_cast<unsigned long long>(r.snapshot.pairs_processed), r.snapshot.fps,
                       static_cast<long long>(uptime_s), r.snapshot.track_us * 1e-3,
                       r.snapshot.recognise_us * 1e-3, r.snapshot.loop_us * 1e-3);
         std::string out = "state: " + std::string(health_name(r.state.health)) +
                           (r.reason.empty() ? "" : " (" + r.reason + ")") +
                           "\nfaults: " + fault_names(r.state.fault_bits) + "\ntracking " +
                           (r.state.tracking_enabled ? "enabled" : "disabled by the controller") +
                           "\n" + line;
         if (r.snapshot.single_camera_sets > 0) {
           out += "frame sets from one camera since start: " +
                  std::to_string(r.snapshot.single_camera_sets) +
                  (r.snapshot.cameras_in_set == 1 ? " (the last one too)" : "") + "\n";
         }
         if (live != nullptr) out += "config: " + live->last_outcome() + "\n";
         return text(out);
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
  interpreter.add({"grid", "grid", "a coarse ASCII top view of the occupancy likelihood", false,
                   [report](const std::vector<std::string>&) {
                     return text(render_top_view(report().snapshot.grid));
                   }});
  interpreter.add({"outputs", "outputs", "Modbus, CAN and lights: counters and state", false,
                   [report](const std::vector<std::string>&) { return text(report().outputs); }});
  interpreter.add({"log", "log level [LEVEL]",
                   "show or set the log level (error, warning, info, debug) until the next reload",
                   false, [](const std::vector<std::string>& args) {
                     if (args.size() < 2 || args[1] != "level" || args.size() > 3) {
                       return text("usage: log level [error|warning|info|debug]\n");
                     }
                     if (args.size() == 3) {
                       const auto level = parse_log_level(args[2]);
                       if (!level) {
                         return text("log level: '" + args[2] +
                                     "' is not a level (expected error, warning, info or debug)\n");
                       }
                       set_log_level(*level);
                     }
                     return text("log level " + std::string(log_level_name(log_level())) + "\n");
                   }});
  if (context.reset_steps) {
    const auto reset = context.reset_steps;
    interpreter.add({"reset", "reset", "restart both hands' step counters from zero", true,
                     [reset](const std::vector<std::string>&) {
                       reset();
                       return text("step counters reset\n");
                     }});
  }
  if (live != nullptr) {
    interpreter.add({"config", "config show|check|get KEY|set KEY VALUE|save",
                     "the configuration: print, validate, one key, change (like a reload), write",
                     false, [&interpreter, live](const std::vector<std::string>& args) {
                       return config_command(interpreter, *live, args);
                     }});
  }
}

DaemonConsole::DaemonConsole(LiveConfig& config, OutputsRunner& outputs,
                             std::shared_ptr<FrameTap> frames)
    : config_(config.started()),
      interpreter_(
          std::function<std::string()>([&config] { return config.applied()->console_pin; })) {
  ConsoleContext context;
  context.report = [&outputs] { return outputs.report(); };
  context.config = &config;
  context.reset_steps = [&outputs] { outputs.reset_steps(); };
  context.started = std::chrono::steady_clock::now();
  add_daemon_commands(interpreter_, context);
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
        if (!reported) log_message(LogLevel::error, std::string(e.what()) + "; retrying every 2 s");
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
