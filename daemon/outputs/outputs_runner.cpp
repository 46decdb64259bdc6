// The runner's loop, the controller commands' effects, and the faults it can see from here.
#include "daemon/outputs/outputs_runner.hpp"

#include <chrono>
#include <cstdio>

namespace handgrid::daemon {
namespace {

// Faster than the cameras' 60 fps, so every pair reaches the outputs.
constexpr auto kPeriod = std::chrono::milliseconds(10);
constexpr std::int64_t kStallTimeoutUs = 1'000'000;
// A drop within this window keeps fault_camera_degraded up, so a burst is seen by a slow poller.
constexpr std::int64_t kDropWindowUs = 2'000'000;

std::int64_t now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void log_line(const std::string& text) {
  std::printf("handgridd: %s\n", text.c_str());
  std::fflush(stdout);
}

}  // namespace

OutputsRunner::OutputsRunner(const DaemonConfig& config, bool recognising) : config_(config) {
  condition_.recognition_expected = config.recognition_enabled;
  condition_.recognition_running = recognising;
  if (config.modbus.tcp.enabled || config.modbus.rtu.enabled) {
    modbus_ = drivers::modbus::make_modbus_server(config.modbus, commands_);
  }
  if (config.can.enabled) can_ = drivers::make_can_output(config.can, commands_);
}

OutputsRunner::~OutputsRunner() { stop(); }

void OutputsRunner::start() {
  if (modbus_) {
    try {
      modbus_->start();
      if (config_.modbus.tcp.enabled) {
        log_line("Modbus TCP on " + config_.modbus.tcp.address + ":" +
                 std::to_string(modbus_->tcp_port()) + " (docs/modbus.md)");
      }
      if (config_.modbus.rtu.enabled) {
        log_line("Modbus RTU slave " + std::to_string(config_.modbus.rtu.slave_id) + " on " +
                 config_.modbus.rtu.device);
      }
    } catch (const drivers::modbus::ModbusError& e) {
      std::fprintf(stderr, "handgridd: %s; tracking goes on without Modbus\n", e.what());
      modbus_.reset();
      modbus_failed_ = true;
    }
  }
  if (can_) {
    can_->start();
    log_line("CAN on " + config_.can.interface + ", identifiers from " +
             std::to_string(config_.can.id_base) + " (config/handgrid.dbc)");
  }
  if (config_.lights_enabled) {
    try {
      gpio_ = drivers::make_gpiod_lines("handgridd");
      lights_ = std::make_unique<drivers::StatusLights>(*gpio_, status_lights_config(config_));
      lights_->start();
      log_line("status lights on GPIO chip " + config_.lights_chip + " (docs/lights.md)");
    } catch (const drivers::GpioError& e) {
      std::fprintf(stderr, "handgridd: %s; tracking goes on without the status lights\n", e.what());
      lights_.reset();
      gpio_.reset();
      lights_failed_ = true;
    }
  }
  thread_ = std::thread([this] { run(); });
}

void OutputsRunner::stop() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
  if (modbus_) modbus_->stop();
  // Outputs go to their safe state: the last status frame says stopping, the lamps go dark.
  if (can_) can_->stop();
  if (lights_) lights_->stop();
}

OutputsRunner::Report OutputsRunner::report() const {
  Report report;
  {
    std::lock_guard lock(report_mutex_);
    report = report_;
  }
  report.outputs = outputs_text();
  return report;
}

// Formatted when the console asks, not on every tick: the outputs' counters are their own
// threads' atomics and locked copies, safe to read from here.
std::string OutputsRunner::outputs_text() const {
  std::string outputs;
  if (modbus_) {
    const auto c = modbus_->counters();
    outputs += "modbus: " + std::to_string(c.requests) + " requests, " +
               std::to_string(c.exceptions) + " exceptions, " + std::to_string(c.clients_accepted) +
               " clients accepted, " + std::to_string(c.malformed_frames) + " malformed frames" +
               (c.rtu_port_failed ? ", RTU port failed" : "") + "\n";
  } else {
    outputs += modbus_failed_ ? "modbus: failed to open (see the log)\n" : "modbus: off\n";
  }
  if (can_) {
    const auto c = can_->status();
    outputs += "can: " + c.interface + (c.fault() ? " FAULT" : " up") + ", " +
               std::to_string(c.commands_received) + " commands received" +
               (c.last_error.empty() ? "" : "; " + c.last_error) + "\n";
  } else {
    outputs += "can: off\n";
  }
  if (lights_) {
    outputs += "lights: on, " + std::to_string(lights_->write_failures()) + " refused writes\n";
  } else {
    outputs += lights_failed_ ? "lights: failed to open (see the log)\n" : "lights: off\n";
  }
  return outputs;
}

void OutputsRunner::offer(const PipelineSnapshot& snapshot) {
  offered_.next() = snapshot;
  offered_.publish();
}

void OutputsRunner::run() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    step(now_us());
    lock.lock();
    wake_.wait_for(lock, kPeriod, [this] { return stopping_; });
  }
  condition_.stopping = true;
  lock.unlock();
  step(now_us());
}

void OutputsRunner::step(std::int64_t now) {
  const PipelineSnapshot& snapshot = offered_.latest();
  for (const auto& command : commands_.take()) apply(command, snapshot);

  if (snapshot.pairs_processed != last_pairs_) {
    last_pairs_ = snapshot.pairs_processed;
    last_pair_change_us_ = now;
  }
  condition_.tracking_stalled =
      snapshot.pairs_processed > 0 && now - last_pair_change_us_ > kStallTimeoutUs;
  const std::uint64_t drops = snapshot.capture_dropped + snapshot.unpaired_dropped;
  if (drops != last_drops_) {
    last_drops_ = drops;
    last_drop_us_ = now;
  }
  condition_.camera_degraded = last_drop_us_ >= 0 && now - last_drop_us_ < kDropWindowUs;

  const bool heartbeat_lost = modbus_ && modbus_->heartbeat_lost();
  if (heartbeat_lost != condition_.heartbeat_lost) {
    log_line(heartbeat_lost ? "controller heartbeat lost: fault until it writes the heartbeat "
                              "register again (outputs.modbus.heartbeat_timeout_s)"
                            : "controller heartbeat back");
  }
  condition_.heartbeat_lost = heartbeat_lost;
  condition_.output_failed = modbus_failed_ || lights_failed_ ||
                             (modbus_ && modbus_->counters().rtu_port_failed) ||
                             (can_ && can_->status().fault());
  const drivers::ApplianceState state = appliance_state_from(snapshot, condition_);
  if (modbus_) modbus_->publish(state);
  if (can_) can_->publish(state);
  if (lights_) lights_->publish(state);

  std::lock_guard lock(report_mutex_);
  report_.state = state;
  report_.snapshot = snapshot;
}

void OutputsRunner::apply(const drivers::ControllerCommand& command,
                          const PipelineSnapshot& snapshot) {
  using Kind = drivers::ControllerCommand::Kind;
  switch (command.kind) {
    case Kind::heartbeat:
      if (!heartbeat_seen_) {
        log_line("controller heartbeat received; it is now watched");
        heartbeat_seen_ = true;
      }
      break;
    case Kind::set_tracking: {
      const bool enable = command.value != 0;
      if (enable != condition_.tracking_enabled) {
        log_line(enable ? "the controller enabled tracking"
                        : "the controller disabled tracking: hands are reported invalid until "
                          "it enables it again");
      }
      condition_.tracking_enabled = enable;
      break;
    }
    case Kind::reset_steps:
      condition_.left_steps_at_reset = snapshot.left.recognition.steps_completed;
      condition_.right_steps_at_reset = snapshot.right.recognition.steps_completed;
      log_line("the controller reset the step counters (left " +
               std::to_string(condition_.left_steps_at_reset) + ", right " +
               std::to_string(condition_.right_steps_at_reset) + " steps before)");
      break;
    case Kind::select_task_model:
      // One model is loaded (recognition.model); it is task model 0.
      if (command.value == 0) {
        condition_.task_model = 0;
        log_line("the controller selected task model 0");
      } else {
        log_line("the controller selected task model " + std::to_string(command.value) +
                 ", but only model 0 (recognition.model) is loaded; keeping 0");
      }
      break;
  }
}

}  // namespace handgrid::daemon
