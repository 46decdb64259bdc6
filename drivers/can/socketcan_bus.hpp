// CanBus on a Linux SocketCAN interface through one CAN_RAW socket: non-blocking, receiving
// only the controller's command identifiers and every error frame, and reopening itself when
// the interface goes down, vanishes or comes back with a new index.
#pragma once

#include "drivers/can/can_bus.hpp"

#include <linux/can.h>

#include <cstdint>
#include <string>

namespace handgrid::drivers {

class SocketCanBus final : public CanBus {
 public:
  // Opens nothing yet: reopen() does, so a missing interface at start is a state the output
  // reports and recovers from, not an exception. fd: send CAN FD frames (same payloads) on an
  // interface whose MTU is CANFD_MTU.
  SocketCanBus(std::string interface, std::uint32_t id_base, bool fd);
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  std::string name() const override { return interface_; }
  bool reopen() override;
  int poll_fd() const override { return socket_; }
  CanSendResult send(const CanFrame& frame) override;
  std::optional<CanFrame> receive() override;
  CanLinkState link_state() const override { return state_; }
  const CanBusCounters& counters() const override { return counters_; }
  const std::string& last_error() const override { return last_error_; }

 private:
  // Closes the socket after `message` (which names the interface and the remedy).
  void close_with(std::string message);
  // Refuses to open, returning false, with `message` as the reason.
  bool refuse(int socket, std::string message);
  void apply_error_frame(canid_t id, const std::uint8_t* data);

  std::string interface_;
  std::uint32_t id_base_;
  bool fd_;
  int socket_ = -1;
  bool opened_before_ = false;
  CanLinkState state_ = CanLinkState::down;
  CanBusCounters counters_;
  std::string last_error_;
};

}  // namespace handgrid::drivers
