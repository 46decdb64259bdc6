// The runner's loop, the controller commands' effects, and the faults it can see from here.
#include "daemon/outputs/outputs_runner.hpp"

#include "daemon/log/daemon_log.hpp"

#include <chrono>
#include <cstdio>

namespace handgrid::daemon {
namespace {

// Faster than the cameras' 60 fps, so every pair reaches the outputs.
constexpr auto kPeriod = std::chrono::milliseconds(10);
// A drop within this window keeps fault_camera_degraded up, so a burst is seen by a slow poller.
constexpr std::int64_t kDropWindowUs = 2'000'000;

std::int64_t now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void log_line(const std::string& text) { log_message(LogLevel::info, text); }

bool delivering(drivers::CameraState state) {
  // Back ends that cannot fail (the replay) report `unknown`; they deliver while running.
  return state == drivers::CameraState::streaming || state == drivers::CameraState::unknown;
}

}  // namespace

HealthTimeouts health_timeouts(const DaemonConfig& config) {
  HealthTimeouts t;
  t.stall_us = config.health_stall_timeout_us;
  t.boot_grace_us = config.health_boot_grace_us;
  t.heartbeat_us = config.modbus.heartbeat_timeout_us;
  return t;
}

OutputsRunner::OutputsRunner(const DaemonConfig& config, bool recognising,
                             CameraHealthSource cameras)
    : config_(config),
      cameras_(std::move(cameras)),
      health_(health_timeouts(config), now_us()),
      recognising_(recognising) {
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
      log_message(LogLevel::error, std::string(e.what()) + "; tracking goes on without Modbus");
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
      log_message(LogLevel::error,
                  std::string(e.what()) + "; tracking goes on without the status lights");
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

void OutputsRunner::set_config_rejected(bool rejected) { config_rejected_ = rejected; }

void OutputsRunner::set_health_timeouts(const HealthTimeouts& timeouts) {
  std::lock_guard lock(timeouts_mutex_);
  timeouts_ = timeouts;
  timeouts_changed_ = true;
}

void OutputsRunner::reset_steps() { console_reset_ = true; }

void OutputsRunner::reset_step_counters(const PipelineSnapshot& snapshot, const char* who) {
  condition_.left_steps_at_reset = snapshot.left.recognition.steps_completed;
  condition_.right_steps_at_reset = snapshot.right.recognition.steps_completed;
  log_line(std::string(who) + " reset the step counters (left " +
           std::to_string(condition_.left_steps_at_reset) + ", right " +
           std::to_string(condition_.right_steps_at_reset) + " steps before)");
}

std::uint16_t OutputsRunner::modbus_tcp_port() const {
  return modbus_ && config_.modbus.tcp.enabled ? modbus_->tcp_port() : 0;
}

void OutputsRunner::run() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    step(now_us());
    lock.lock();
    wake_.wait_for(lock, kPeriod, [this] { return stopping_; });
  }
  stopping_published_ = true;
  lock.unlock();
  step(now_us());
}

void OutputsRunner::step(std::int64_t now) {
  const PipelineSnapshot& snapshot = offered_.latest();
  for (const auto& command : commands_.take()) apply(command, snapshot, now);
  if (console_reset_.exchange(false)) reset_step_counters(snapshot, "the console");
  {
    std::lock_guard lock(timeouts_mutex_);
    if (timeouts_changed_) health_.set_timeouts(timeouts_);
    timeouts_changed_ = false;
  }

  HealthInputs in;
  in.now_us = now;
  if (snapshot.pairs_processed != last_pairs_) {
    last_pairs_ = snapshot.pairs_processed;
    last_pair_change_us_ = now;
  }
  in.last_pair_us = snapshot.pairs_processed > 0 ? last_pair_change_us_ : 0;
  const std::uint64_t drops = snapshot.capture_dropped + snapshot.unpaired_dropped;
  if (drops != last_drops_) {
    last_drops_ = drops;
    last_drop_us_ = now;
  }
  in.cameras_dropping = last_drop_us_ >= 0 && now - last_drop_us_ < kDropWindowUs;
  if (cameras_) {
    const auto cameras = cameras_();
    in.cameras_configured = static_cast<int>(cameras.size());
    in.cameras_streaming = 0;
    for (std::size_t i = 0; i < cameras.size(); ++i) {
      const drivers::CameraHealth& camera = cameras[i].health;
      if (delivering(camera.state)) ++in.cameras_streaming;
      if (camera.state == drivers::CameraState::lost ||
          camera.state == drivers::CameraState::reopening) {
        ++in.cameras_lost;
      }
      in.cameras.push_back(
          {"cam" + std::to_string(i) + " (" + cameras[i].name + ")", delivering(camera.state)});
    }
  } else {
    in.cameras_streaming = in.cameras_configured;
  }
  in.tracking_enabled = condition_.tracking_enabled;
  in.recognition_ok = recognising_ || !config_.recognition_enabled;
  const bool output_failed = modbus_failed_ || lights_failed_ ||
                             (modbus_ && modbus_->counters().rtu_port_failed) ||
                             (can_ && can_->status().fault());
  in.output_fault_bits = output_failed ? drivers::fault_output : 0;
  // The heartbeat is watched from the controller's first write on, by Modbus or CAN alike.
  in.heartbeat_required = last_heartbeat_us_ != 0 && config_.modbus.heartbeat_timeout_us > 0;
  in.last_heartbeat_us = last_heartbeat_us_;
  in.config_rejected = config_rejected_;
  in.stopping = stopping_published_;

  HealthReport health = health_.evaluate(in);
  // The bit says recognition is not running, also when the configuration turned it off.
  if (!recognising_) health.fault_bits |= drivers::fault_recognition_off;
  if (health.health != last_health_ || health.reason != last_reason_) {
    log_message(health.health == drivers::Health::fault ? LogLevel::warning : LogLevel::info,
                "health " + std::string(health_name(health.health)) +
                    (health.reason.empty() ? std::string() : ": " + health.reason));
    last_health_ = health.health;
    last_reason_ = health.reason;
  }
  const drivers::ApplianceState state = appliance_state_from(snapshot, condition_, health);
  if (modbus_) modbus_->publish(state);
  if (can_) can_->publish(state);
  if (lights_) lights_->publish(state);

  std::lock_guard lock(report_mutex_);
  report_.state = state;
  report_.reason = health.reason;
  report_.snapshot = snapshot;
}

void OutputsRunner::apply(const drivers::ControllerCommand& command,
                          const PipelineSnapshot& snapshot, std::int64_t now) {
  using Kind = drivers::ControllerCommand::Kind;
  switch (command.kind) {
    case Kind::heartbeat:
      if (last_heartbeat_us_ == 0) {
        log_line("controller heartbeat received; it is now watched");
      }
      last_heartbeat_us_ = now;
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
      reset_step_counters(snapshot, "the controller");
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
