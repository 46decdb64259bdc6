// The one interface a CAN back end implements: SocketCAN on the board and in the test VM, an
// in-memory bus in the host tests. Only the CAN output's thread calls it; nothing here blocks.
#pragma once

#include "drivers/can/can_frame.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace handgrid::drivers {

// The controller's error state as the kernel reports it in error frames, plus `down` for an
// interface that is down, missing, or not yet opened.
enum class CanLinkState : std::uint8_t {
  down,
  error_active,   // normal
  error_warning,  // error counters past 96: the bus is noisy
  error_passive,  // error counters past 127: our frames may not get through
  bus_off,        // the controller left the bus; only a restart (restart-ms) brings it back
};

enum class CanSendResult : std::uint8_t {
  sent,        // handed to the kernel
  queue_full,  // ENOBUFS or a full socket buffer: try again later
  down,        // the bus is closed; reopen() first
  refused,     // the kernel rejected this frame for good; it is dropped and counted
};

struct CanBusCounters {
  std::uint64_t error_frames = 0;    // every error frame the kernel reported
  std::uint64_t bus_off_events = 0;  // transitions into bus-off
  std::uint64_t restarts = 0;        // bus-off recoveries the kernel reported
  std::uint64_t reopens = 0;         // successful opens after the first
  std::uint64_t send_failures = 0;   // writes refused for reasons other than a full queue
  std::uint64_t ignored_frames = 0;  // remote, extended or CAN FD frames not meant for us
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  // The interface, e.g. "can0", for logs and the console.
  virtual std::string name() const = 0;
  // Opens the bus when it is closed; true when it is open afterwards. Cheap to call when open.
  virtual bool reopen() = 0;
  // A descriptor that polls readable when a frame or an error is waiting; -1 while closed.
  virtual int poll_fd() const = 0;
  virtual CanSendResult send(const CanFrame& frame) = 0;
  // The next received data frame, or nothing when none is waiting. Error frames and interface
  // failures are absorbed here and show in link_state() and counters().
  virtual std::optional<CanFrame> receive() = 0;
  virtual CanLinkState link_state() const = 0;
  virtual const CanBusCounters& counters() const = 0;
  // What went wrong last, naming the interface and what to do; empty when nothing did.
  virtual const std::string& last_error() const = 0;
};

}  // namespace handgrid::drivers
