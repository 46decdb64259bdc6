// The CAN output: sends the latest ApplianceState as config/handgrid.dbc's frames (motion per
// tracked frame pair, actions on change, status at 10 Hz) and passes the controller's command
// frames to a ControllerCommandSink. Runs on its own thread; publish() never waits for it.
#pragma once

#include "drivers/can/can_bus.hpp"
#include "drivers/can/can_transmit_queue.hpp"
#include "drivers/can/latest_value.hpp"
#include "drivers/outputs/appliance_state.hpp"

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace handgrid::drivers {

struct CanOutputStatus {
  std::string interface;
  CanLinkState link = CanLinkState::down;
  CanBusCounters bus;
  CanTransmitCounters transmit;
  std::uint64_t commands_received = 0;
  std::uint64_t commands_too_short = 0;  // command identifiers with too few bytes
  std::string last_error;                // names the interface and what to do
  // Nothing reaches the controller: set fault_output.
  bool fault() const { return link == CanLinkState::down || link == CanLinkState::bus_off; }
};

class CanOutput {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kStatusPeriod{100};
  static constexpr std::chrono::milliseconds kActionRefreshPeriod{1000};
  static constexpr std::chrono::milliseconds kReopenPeriod{500};
  // The kernel does not say when its queue has room again; pending frames are retried this
  // often.
  static constexpr std::chrono::milliseconds kRetryPeriod{2};
  static constexpr std::size_t kTransmitQueueFrames = 16;

  CanOutput(std::uint32_t id_base, std::unique_ptr<CanBus> bus, ControllerCommandSink& sink);
  ~CanOutput();
  CanOutput(const CanOutput&) = delete;
  CanOutput& operator=(const CanOutput&) = delete;

  // Producer side, any one thread: a copy of the newest state. Wait-free apart from one
  // non-blocking eventfd write that wakes the output's thread.
  void publish(const ApplianceState& state);

  void start();
  // Sends a last status frame of the newest state (publish Health::stopping first), then joins.
  void stop();

  // A copy for the console and the health state machine.
  CanOutputStatus status() const;

  // One pass of the output's loop at `now`: reopens a closed bus when due, delivers received
  // commands, queues what is due and sends. The thread calls it; tests call it directly, with
  // the times they choose, on an output they never start().
  void service(Clock::time_point now);
  // When service() next has something to do, if nothing arrives before.
  Clock::time_point next_deadline() const;

 private:
  void run();
  void deliver_commands();
  void queue_due_frames(Clock::time_point now);
  void queue_status();
  void update_status();

  struct ActionKey {
    bool decided = false;
    Action action = Action::idle;
    Action last_step = Action::idle;
    std::uint32_t steps = 0;
    friend bool operator==(const ActionKey&, const ActionKey&) = default;
  };

  std::uint32_t id_base_;
  std::unique_ptr<CanBus> bus_;
  ControllerCommandSink& sink_;
  LatestValue<ApplianceState> latest_;
  int wake_fd_ = -1;

  // Owned by the output's thread (or the test calling service()).
  CanTransmitQueue queue_{kTransmitQueueFrames};
  ApplianceState state_;
  bool have_state_ = false;
  std::optional<std::uint32_t> last_motion_frame_;
  std::array<std::optional<ActionKey>, 2> last_action_;
  std::array<Clock::time_point, 2> last_action_sent_{};
  bool resend_actions_ = false;
  std::uint8_t alive_counter_ = 0;
  Clock::time_point next_status_ = Clock::time_point::min();
  Clock::time_point next_reopen_ = Clock::time_point::min();
  Clock::time_point next_retry_ = Clock::time_point::max();
  std::uint64_t commands_received_ = 0;
  std::uint64_t commands_too_short_ = 0;

  mutable std::mutex status_mutex_;
  CanOutputStatus status_;

  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace handgrid::drivers
