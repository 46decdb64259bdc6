// handgridd: the appliance's daemon. Opens the cameras named in the configuration (a replay of
// the embedded simulated recording by default), tracks both hands and reports them.
#include "base/command_line.hpp"
#include "daemon/config/daemon_config.hpp"
#include "daemon/config/live_config.hpp"
#include "daemon/console/cams_command.hpp"
#include "daemon/console/daemon_console.hpp"
#include "daemon/console/record_command.hpp"
#include "daemon/daemon_setup.hpp"
#include "daemon/health/health_monitor.hpp"
#include "daemon/log/daemon_log.hpp"
#include "daemon/outputs/outputs_runner.hpp"
#include "daemon/pipeline/tracking_pipeline.hpp"
#include "daemon/systemd/service_notifier.hpp"
#include "formats/format_error.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <iostream>

namespace {

using handgrid::daemon::PipelineSnapshot;

void print_hand(const char* name, const handgrid::daemon::HandSnapshot& hand) {
  if (hand.valid) {
    std::printf(" %s=(%6.3f %6.3f %6.3f)", name, hand.position_m[0], hand.position_m[1],
                hand.position_m[2]);
  } else {
    std::printf(" %s=(  --     --     -- )", name);
  }
  if (hand.recognition.decided) {
    std::printf(" %-12s", std::string(handgrid::action_name(hand.recognition.action)).c_str());
  }
}

void print_step(const char* name, const handgrid::daemon::HandRecognition& recognised) {
  std::printf("  %s hand finished %s (%.2f s), %llu steps so far\n", name,
              std::string(handgrid::action_name(recognised.last_step)).c_str(),
              recognised.last_step_duration_s,
              static_cast<unsigned long long>(recognised.steps_completed));
}

// Prints one live line, and a line for each hand whose step count moved since `previous`.
void print_snapshot(const PipelineSnapshot& s, const PipelineSnapshot& previous) {
  std::printf("t=%8.3fs pairs=%6llu fps=%5.1f track=%6.2fms", static_cast<double>(s.t_us) * 1e-6,
              static_cast<unsigned long long>(s.pairs_processed), s.fps, s.track_us * 1e-3);
  print_hand("left", s.left);
  print_hand("right", s.right);
  std::printf("\n");
  if (s.left.recognition.steps_completed != previous.left.recognition.steps_completed) {
    print_step("left", s.left.recognition);
  }
  if (s.right.recognition.steps_completed != previous.right.recognition.steps_completed) {
    print_step("right", s.right.recognition);
  }
  std::fflush(stdout);
}

int run(const std::vector<std::string>& args) {
  handgrid::CommandLine cli("handgridd",
                            "Tracks both hands of the worker with two cameras and reports them.\n"
                            "Without --config it uses <prefix>/etc/handgrid/handgrid.yaml when "
                            "present, else the embedded\ndefault: a looping replay of the "
                            "simulated recording shipped in share/handgrid.");
  cli.option("config", "FILE", "configuration file (YAML)")
      .flag("check-config", "validate the configuration, print every problem, exit 0 or 1")
      .flag("config-reference", "print the reference of every configuration key (Markdown)")
      .option("pairs", "N", "stop after N frame pairs (0: run until SIGINT/SIGTERM)", "0")
      .flag("version", "print the version and exit");
  if (!cli.parse(args)) return 0;
  if (cli.get_flag("version")) {
    std::cout << "handgridd " << HANDGRID_VERSION << "\n";
    return 0;
  }
  if (cli.get_flag("config-reference")) {
    std::cout << handgrid::daemon::config_reference_markdown();
    return 0;
  }

  const handgrid::daemon::DaemonConfig config =
      handgrid::daemon::resolve_config(cli.has("config") ? cli.get("config") : std::string());
  if (cli.get_flag("check-config")) {
    std::cout << "handgridd: configuration "
              << (config.source.empty() ? std::string("(embedded default)")
                                        : config.source.string())
              << " is valid\n";
    return 0;
  }

  // Block the stop and reload signals in every thread; the main thread takes them with
  // sigtimedwait, so they are handled outside any signal handler.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  namespace d = handgrid::daemon;
  d::PipelineOptions options;
  options.max_pairs = static_cast<std::uint64_t>(cli.get_int("pairs", 0, 1'000'000'000));
  options.frame_tap = std::make_shared<d::FrameTap>(2);
  auto pipeline = d::make_pipeline(config, options);
  std::cout << "handgridd " << HANDGRID_VERSION << ": " << pipeline.description << "\n"
            << "handgridd: tracking; Ctrl-C stops, SIGHUP reloads the configuration" << std::endl;
  d::TrackingPipeline& tracking = *pipeline.pipeline;
  d::OutputsRunner outputs(config, pipeline.recognising,
                           [&tracking] { return tracking.camera_reports(); });
  // The live keys, as the started configuration and every accepted reload set them.
  std::atomic<double> print_hz{config.hand_positions_hz};
  d::LiveConfig live(
      config,
      [&outputs, &print_hz](const d::DaemonConfig& applied) {
        d::set_log_level(d::parse_log_level(applied.log_level).value_or(d::LogLevel::info));
        print_hz = applied.hand_positions_hz;
        outputs.set_health_timeouts(d::health_timeouts(applied));
      },
      [&outputs](bool rejected) { outputs.set_config_rejected(rejected); });
  outputs.start();
  d::DaemonConsole console(live, outputs, options.frame_tap);
  console.add_command(d::record_command(*tracking.recorder()));
  console.add_command(d::cams_command(
      [&tracking] { return tracking.camera_reports(); },
      [&outputs] {
        const d::PipelineSnapshot snapshot = outputs.report().snapshot;
        return d::PairingCounters{snapshot.capture_dropped, snapshot.unpaired_dropped};
      },
      [] { return std::chrono::steady_clock::now(); }));
  console.start();
  tracking.start();
  // READY=1 once the cameras are open and the loop runs: systemd (Type=notify) starts the units
  // that wait for us only then.
  d::ServiceNotifier systemd;
  systemd.ready();
  systemd.status("tracking: " + pipeline.description);

  // The snapshot has one reader, this thread: it hands every snapshot to the outputs at 100 Hz
  // and prints at the configured rate.
  const timespec wait{0, 10'000'000L};
  auto next_print = std::chrono::steady_clock::now();
  auto next_status = next_print;
  std::string status_line;
  PipelineSnapshot printed;
  std::uint64_t watched_pairs = 0;
  int signal_number = 0;
  while (!tracking.finished()) {
    signal_number = sigtimedwait(&signals, nullptr, &wait);
    if (signal_number == SIGHUP) {
      const std::string outcome = live.reload_from_file();
      d::log_message(live.rejected() ? d::LogLevel::error : d::LogLevel::info, outcome);
      signal_number = 0;
    }
    if (signal_number > 0) break;
    const PipelineSnapshot& snapshot = tracking.snapshot();
    // The watchdog is fed only while the frame loop moves on: a stalled loop stops the
    // WATCHDOG=1 messages and systemd restarts the service.
    if (snapshot.pairs_processed != watched_pairs) {
      watched_pairs = snapshot.pairs_processed;
      systemd.watchdog(std::chrono::duration_cast<std::chrono::microseconds>(
                           std::chrono::steady_clock::now().time_since_epoch())
                           .count());
    }
    outputs.offer(snapshot);
    const auto now = std::chrono::steady_clock::now();
    // `systemctl status` shows the state, its reason and the frame rate, once a second.
    if (systemd.enabled() && now >= next_status) {
      next_status = now + std::chrono::seconds(1);
      const auto report = outputs.report();
      char rate[32];
      std::snprintf(rate, sizeof rate, "%.1f fps", snapshot.fps);
      const std::string line = std::string(d::health_name(report.state.health)) +
                               (report.reason.empty() ? "" : " (" + report.reason + ")") + ", " +
                               rate;
      if (line != status_line) systemd.status(line);
      status_line = line;
    }
    const double hz = print_hz;
    if (hz > 0 && snapshot.pairs_processed != printed.pairs_processed && now >= next_print) {
      print_snapshot(snapshot, printed);
      printed = snapshot;
      next_print = now + std::chrono::nanoseconds(static_cast<long>(1e9 / hz));
    }
  }
  systemd.stopping();
  tracking.stop();
  const PipelineSnapshot& last = tracking.snapshot();
  outputs.offer(last);
  console.stop();
  outputs.stop();
  if (print_hz > 0 && last.pairs_processed != printed.pairs_processed) {
    print_snapshot(last, printed);
  }
  std::cout << "handgridd: stopped" << (signal_number > 0 ? " on signal" : "") << " after "
            << last.pairs_processed << " frame pairs (" << last.capture_dropped
            << " frames dropped, " << last.unpaired_dropped << " unpaired)" << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const handgrid::UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const handgrid::daemon::ConfigError& e) {
    std::cerr << e.what() << "\nhandgridd: configuration rejected; nothing was started\n";
    return 1;
  } catch (const handgrid::formats::FormatError& e) {
    std::cerr << "handgridd: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "handgridd: " << e.what() << "\n";
    return 1;
  }
}
