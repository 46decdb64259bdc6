// The daemon's diagnostics console: the commands a field engineer types (status, hands,
// actions, grid, outputs, config, log, reset, version here; cams, record, calibrate and selftest
// from the parts whose state they show) over the configured UART or the
// daemon's stdin, on a thread of its own that reads only published copies of the appliance's
// state.
#pragma once

#include "daemon/config/daemon_config.hpp"
#include "daemon/config/live_config.hpp"
#include "daemon/console/calibrate_frame_tap.hpp"
#include "daemon/console/command_interpreter.hpp"
#include "daemon/outputs/outputs_runner.hpp"

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace handgrid::daemon {

// What the commands read and act on.
struct ConsoleContext {
  std::function<OutputsRunner::Report()> report;
  LiveConfig* config = nullptr;       // config show|check|get|set|save, the reload outcome
  std::function<void()> reset_steps;  // `reset`
  std::chrono::steady_clock::time_point started;
};

// The console's commands; shared by the serial console and tests.
void add_daemon_commands(CommandInterpreter& interpreter, const ConsoleContext& context);

class DaemonConsole {
 public:
  // Serves the started configuration's console.device; the PIN follows reloads. frames: the
  // cameras for `calibrate` and `selftest`; without it they only report.
  DaemonConsole(LiveConfig& config, OutputsRunner& outputs,
                std::shared_ptr<FrameTap> frames = nullptr);
  ~DaemonConsole();
  DaemonConsole(const DaemonConsole&) = delete;
  DaemonConsole& operator=(const DaemonConsole&) = delete;

  // Starts serving console.device; does nothing when it is empty. A device that cannot be opened
  // or that hangs up (a cable pulled) is retried every two seconds, never stopping the daemon.
  void start();
  void stop();
  // Adds a command of another part of the daemon (e.g. `record`); before start() only.
  void add_command(ConsoleCommand command) { interpreter_.add(std::move(command)); }

 private:
  void run();

  const DaemonConfig& config_;  // the started one: console.device and baud need a restart
  CommandInterpreter interpreter_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace handgrid::daemon
