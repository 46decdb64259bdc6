// The daemon's diagnostics console: the commands a field engineer types (status, hands,
// actions, cams, outputs, config, version) over the configured UART or the daemon's stdin, on
// a thread of its own that reads only published copies of the appliance's state.
#pragma once

#include "daemon/config/daemon_config.hpp"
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

// The console's commands over a source of reports; shared by the serial console and tests.
void add_daemon_commands(CommandInterpreter& interpreter, const DaemonConfig& config,
                         std::function<OutputsRunner::Report()> report,
                         std::chrono::steady_clock::time_point started);

class DaemonConsole {
 public:
  // frames: the cameras for `calibrate` and `selftest`; without it they only report.
  DaemonConsole(const DaemonConfig& config, const OutputsRunner& outputs,
                std::shared_ptr<FrameTap> frames = nullptr);
  ~DaemonConsole();
  DaemonConsole(const DaemonConsole&) = delete;
  DaemonConsole& operator=(const DaemonConsole&) = delete;

  // Starts serving console.device; does nothing when it is empty. A device that cannot be opened
  // or that hangs up (a cable pulled) is retried every two seconds, never stopping the daemon.
  void start();
  void stop();

 private:
  void run();

  const DaemonConfig& config_;
  CommandInterpreter interpreter_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace handgrid::daemon
