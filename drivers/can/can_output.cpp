// The CAN output's loop (can_output.hpp).
#include "drivers/can/can_output.hpp"

#include "drivers/can/can_frame_codec.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace handgrid::drivers {
namespace {

// A flood of command frames must not starve sending; the rest waits for the next pass.
constexpr int kMaxCommandsPerPass = 64;
// The loop wakes at least this often even with nothing due, so stop() is never missed.
constexpr std::chrono::milliseconds kLongestSleep{1000};

constexpr std::array<HandSide, 2> kSides = {HandSide::left, HandSide::right};

}  // namespace

CanOutput::CanOutput(std::uint32_t id_base, std::unique_ptr<CanBus> bus,
                     ControllerCommandSink& sink)
    : id_base_(id_base), bus_(std::move(bus)), sink_(sink) {
  if (id_base_ > kHighestCanIdBase) {
    throw std::invalid_argument("CAN id_base " + std::to_string(id_base_) + " is above " +
                                std::to_string(kHighestCanIdBase) +
                                ": the command identifiers would not be standard 11-bit ones");
  }
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd_ < 0) {
    throw std::runtime_error(std::string("CAN output: cannot create its wake-up eventfd: ") +
                             std::strerror(errno));
  }
  status_.interface = bus_->name();
}

CanOutput::~CanOutput() {
  stop();
  ::close(wake_fd_);
}

void CanOutput::publish(const ApplianceState& state) {
  latest_.publish(state);
  const std::uint64_t one = 1;
  // Full only after 2^64-2 unread wake-ups; a failed write just means the thread is awake.
  [[maybe_unused]] const ssize_t ignored = ::write(wake_fd_, &one, sizeof one);
}

void CanOutput::start() {
  if (thread_.joinable()) return;
  stopping_ = false;
  thread_ = std::thread([this] { run(); });
}

void CanOutput::stop() {
  if (!thread_.joinable()) return;
  stopping_ = true;
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t ignored = ::write(wake_fd_, &one, sizeof one);
  thread_.join();
  latest_.take_fresh(state_);
  if (bus_->link_state() != CanLinkState::down) {
    queue_status();
    queue_.flush(*bus_);
  }
  update_status();
}

void CanOutput::run() {
  while (!stopping_) {
    service(Clock::now());
    const auto wait =
        std::clamp(std::chrono::ceil<std::chrono::milliseconds>(next_deadline() - Clock::now()),
                   std::chrono::milliseconds(0), kLongestSleep);
    std::array<pollfd, 2> fds{pollfd{wake_fd_, POLLIN, 0}, pollfd{bus_->poll_fd(), POLLIN, 0}};
    const nfds_t count = fds[1].fd >= 0 ? 2 : 1;
    if (::poll(fds.data(), count, static_cast<int>(wait.count())) > 0 &&
        (fds[0].revents & POLLIN)) {
      std::uint64_t wakeups = 0;
      [[maybe_unused]] const ssize_t ignored = ::read(wake_fd_, &wakeups, sizeof wakeups);
    }
  }
}

void CanOutput::service(Clock::time_point now) {
  if (bus_->link_state() == CanLinkState::down && now >= next_reopen_) {
    next_reopen_ = now + kReopenPeriod;
    // A controller that lost us must learn the current actions again without waiting.
    if (bus_->reopen()) resend_actions_ = true;
  }
  deliver_commands();
  if (latest_.take_fresh(state_)) have_state_ = true;
  queue_due_frames(now);
  queue_.flush(*bus_);
  next_retry_ = queue_.empty() ? Clock::time_point::max() : now + kRetryPeriod;
  update_status();
}

void CanOutput::deliver_commands() {
  for (int i = 0; i < kMaxCommandsPerPass; ++i) {
    const std::optional<CanFrame> frame = bus_->receive();
    if (!frame) return;
    const DecodedCommand decoded = decode_command(*frame, id_base_);
    switch (decoded.result) {
      case CommandDecoding::command:
        ++commands_received_;
        sink_.submit(decoded.command);
        break;
      case CommandDecoding::no_op:
        ++commands_received_;
        break;
      case CommandDecoding::too_short:
        ++commands_too_short_;
        break;
      case CommandDecoding::not_a_command:
        break;
    }
  }
}

void CanOutput::queue_due_frames(Clock::time_point now) {
  const bool open = bus_->link_state() != CanLinkState::down;
  if (now >= next_status_) {
    if (open) queue_status();
    next_status_ = next_status_ == Clock::time_point::min() ? now + kStatusPeriod
                                                            : next_status_ + kStatusPeriod;
    if (next_status_ <= now) next_status_ = now + kStatusPeriod;
  }
  if (!open || !have_state_) return;
  if (last_motion_frame_ != state_.frame_counter) {
    last_motion_frame_ = state_.frame_counter;
    for (const HandSide side : kSides) {
      queue_.push(encode_position(state_, side, id_base_), CanFrameKind::motion);
      queue_.push(encode_velocity(state_, side, id_base_), CanFrameKind::motion);
    }
  }
  for (const HandSide side : kSides) {
    const HandState& hand = side == HandSide::left ? state_.left : state_.right;
    const ActionKey key{hand.action_decided, hand.action, hand.last_step, hand.steps_completed};
    const auto i = static_cast<std::size_t>(side);
    if (resend_actions_ || last_action_[i] != key ||
        now >= last_action_sent_[i] + kActionRefreshPeriod) {
      queue_.push(encode_action(state_, side, id_base_), CanFrameKind::other);
      last_action_[i] = key;
      last_action_sent_[i] = now;
    }
  }
  resend_actions_ = false;
}

void CanOutput::queue_status() {
  queue_.push(encode_status(state_, alive_counter_, id_base_), CanFrameKind::other);
  alive_counter_ = static_cast<std::uint8_t>((alive_counter_ + 1) & 0x0F);
}

CanOutput::Clock::time_point CanOutput::next_deadline() const {
  Clock::time_point deadline = std::min(next_status_, next_retry_);
  if (bus_->link_state() == CanLinkState::down) return std::min(deadline, next_reopen_);
  for (std::size_t side = 0; side < last_action_.size(); ++side) {
    if (last_action_[side]) {
      deadline = std::min(deadline, last_action_sent_[side] + kActionRefreshPeriod);
    }
  }
  return deadline;
}

void CanOutput::update_status() {
  const std::lock_guard lock(status_mutex_);
  status_.link = bus_->link_state();
  status_.bus = bus_->counters();
  status_.transmit = queue_.counters();
  status_.commands_received = commands_received_;
  status_.commands_too_short = commands_too_short_;
  status_.last_error = bus_->last_error();
}

CanOutputStatus CanOutput::status() const {
  const std::lock_guard lock(status_mutex_);
  return status_;
}

}  // namespace handgrid::drivers
