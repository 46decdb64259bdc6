// The outputs' own thread: at its own rate it takes the latest snapshot the main thread offered,
// applies the controller's commands, asks the health state machine for its verdict, builds the
// ApplianceState and publishes it to the outputs (Modbus, CAN, the status lights). Nothing here can
// hold up the tracking loop: offer() only swaps a buffer, and every output serves its clients in
// its own threads.
#pragma once

#include "daemon/config/daemon_config.hpp"
#include "daemon/console/cams_command.hpp"
#include "daemon/health/health_monitor.hpp"
#include "daemon/outputs/appliance_state_builder.hpp"
#include "daemon/outputs/command_queue.hpp"
#include "daemon/pipeline/snapshot_buffer.hpp"
#include "drivers/can/can_output.hpp"
#include "drivers/gpio/gpio_lines.hpp"
#include "drivers/gpio/gpiod_lines.hpp"
#include "drivers/gpio/status_lights.hpp"
#include "drivers/modbus/modbus_server.hpp"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace handgrid::daemon {

// Each camera's name and health, asked for at the runner's rate
// (TrackingPipeline::camera_reports).
using CameraHealthSource = std::function<std::vector<CameraReport>()>;

// The health state machine's timeouts from the configuration (health.*, the Modbus heartbeat).
HealthTimeouts health_timeouts(const DaemonConfig& config);

class OutputsRunner {
 public:
  // recognising: whether the pipeline runs the recogniser (RunningPipeline::recognising).
  // Without a camera source both cameras count as delivering while pairs arrive.
  OutputsRunner(const DaemonConfig& config, bool recognising, CameraHealthSource cameras = {});
  ~OutputsRunner();
  OutputsRunner(const OutputsRunner&) = delete;
  OutputsRunner& operator=(const OutputsRunner&) = delete;

  // Opens the outputs; one that cannot open is reported on stderr and raises fault_output, and
  // tracking goes on without it.
  void start();
  // Publishes the stopping state, then closes the outputs.
  void stop();
  // From the one thread that reads the pipeline's snapshot.
  void offer(const PipelineSnapshot& snapshot);

  // Any thread. A rejected reload raises fault_config until a good one; the reason is shown by
  // `status`.
  void set_config_rejected(bool rejected);
  void set_health_timeouts(const HealthTimeouts& timeouts);
  // The console's `reset`: the step counters restart from zero, as on the controller's command.
  void reset_steps();
  // The Modbus TCP port listened on; 0 without Modbus TCP.
  std::uint16_t modbus_tcp_port() const;

  // The latest published state and what each output says of itself, for the console; a copy
  // under a lock held only for the copy.
  struct Report {
    drivers::ApplianceState state;
    std::string reason;  // why the state is not `running`; empty when it is
    PipelineSnapshot snapshot;
    std::string outputs;  // one line per output, formatted by report()
  };
  Report report() const;

 private:
  void run();
  void step(std::int64_t now_us);
  void apply(const drivers::ControllerCommand& command, const PipelineSnapshot& snapshot,
             std::int64_t now);
  std::string outputs_text() const;
  void reset_step_counters(const PipelineSnapshot& snapshot, const char* who);

  const DaemonConfig config_;
  CameraHealthSource cameras_;
  CommandQueue commands_;
  std::unique_ptr<drivers::modbus::ModbusServer> modbus_;
  std::unique_ptr<drivers::CanOutput> can_;
  std::unique_ptr<drivers::GpioLines> gpio_;
  std::unique_ptr<drivers::StatusLights> lights_;
  SnapshotBuffer<PipelineSnapshot> offered_;

  // Runner thread only.
  OutputsCondition condition_;
  HealthMonitor health_;
  bool recognising_;
  bool stopping_published_ = false;
  bool modbus_failed_ = false;
  bool lights_failed_ = false;
  std::int64_t last_heartbeat_us_ = 0;  // 0: the controller never wrote one
  std::uint64_t last_pairs_ = 0;
  std::int64_t last_pair_change_us_ = 0;
  std::uint64_t last_drops_ = 0;
  std::int64_t last_drop_us_ = -1;
  drivers::Health last_health_ = drivers::Health::booting;
  std::string last_reason_;

  std::atomic<bool> config_rejected_{false};
  std::atomic<bool> console_reset_{false};
  std::mutex timeouts_mutex_;
  HealthTimeouts timeouts_;
  bool timeouts_changed_ = false;

  mutable std::mutex report_mutex_;
  Report report_;

  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace handgrid::daemon
