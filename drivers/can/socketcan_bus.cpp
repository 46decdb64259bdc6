// SocketCAN back end of CanBus (can_bus.hpp).
#include "drivers/can/socketcan_bus.hpp"

#include "drivers/can/can_frame_codec.hpp"

#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

namespace handgrid::drivers {
namespace {

// A burst of error frames must not keep the output from sending; the rest waits for the next
// call.
constexpr int kMaxReadsPerReceive = 64;

bool interface_gone(int error) {
  return error == ENETDOWN || error == ENODEV || error == ENXIO || error == EBADF;
}

std::string bring_up_hint(const std::string& interface) {
  return "bring it up with `ip link set " + interface +
         " up type can bitrate 500000 restart-ms 100` (docs/can.md)";
}

}  // namespace

SocketCanBus::SocketCanBus(std::string interface, std::uint32_t id_base, bool fd)
    : interface_(std::move(interface)), id_base_(id_base), fd_(fd) {}

SocketCanBus::~SocketCanBus() {
  if (socket_ >= 0) ::close(socket_);
}

bool SocketCanBus::refuse(int socket, std::string message) {
  ::close(socket);
  last_error_ = std::move(message);
  return false;
}

bool SocketCanBus::reopen() {
  if (socket_ >= 0) return true;
  const int s = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (s < 0) {
    last_error_ = "CAN " + interface_ + ": cannot open a CAN_RAW socket (" + std::strerror(errno) +
                  "); is the can-raw kernel module available?";
    return false;
  }
  ifreq ifr{};
  if (interface_.empty() || interface_.size() >= IFNAMSIZ) {
    return refuse(s, "CAN interface name '" + interface_ + "' is not a valid interface name");
  }
  std::memcpy(ifr.ifr_name, interface_.c_str(), interface_.size());
  if (::ioctl(s, SIOCGIFINDEX, &ifr) < 0) {
    return refuse(s, "CAN " + interface_ + ": no such interface (" + std::strerror(errno) +
                         "); check `ip link show " + interface_ +
                         "`, the CAN adapter and the board's overlay");
  }
  const int index = ifr.ifr_ifindex;
  if (::ioctl(s, SIOCGIFFLAGS, &ifr) < 0 || (ifr.ifr_flags & IFF_UP) == 0) {
    return refuse(s, "CAN " + interface_ + " is down; " + bring_up_hint(interface_));
  }
  if (fd_) {
    if (::ioctl(s, SIOCGIFMTU, &ifr) < 0 || ifr.ifr_mtu != static_cast<int>(CANFD_MTU)) {
      return refuse(s, "CAN " + interface_ +
                           " is not in CAN FD mode; set it up with `fd on dbitrate ...` or "
                           "set can.fd to false");
    }
    const int on = 1;
    if (::setsockopt(s, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) < 0) {
      return refuse(s, "CAN " + interface_ + ": the kernel refuses CAN FD frames (" +
                           std::strerror(errno) + "); set can.fd to false");
    }
  }
  // Only the controller's command identifiers, as standard data frames (no RTR, no 29-bit).
  constexpr std::array kCommands = {
      CanFrameOffset::command_tracking, CanFrameOffset::command_reset_steps,
      CanFrameOffset::command_select_model, CanFrameOffset::command_heartbeat};
  std::array<can_filter, kCommands.size()> filters{};
  for (std::size_t i = 0; i < kCommands.size(); ++i) {
    filters[i].can_id = can_id(id_base_, kCommands[i]);
    filters[i].can_mask = CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG;
  }
  const can_err_mask_t all_errors = CAN_ERR_MASK;
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = index;
  if (::setsockopt(s, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(), sizeof filters) < 0 ||
      ::setsockopt(s, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &all_errors, sizeof all_errors) < 0 ||
      ::bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address) < 0) {
    return refuse(s, "CAN " + interface_ + ": cannot bind (" + std::strerror(errno) + ")");
  }
  socket_ = s;
  state_ = CanLinkState::error_active;
  if (opened_before_) ++counters_.reopens;
  opened_before_ = true;
  last_error_.clear();
  return true;
}

void SocketCanBus::close_with(std::string message) {
  if (socket_ >= 0) ::close(socket_);
  socket_ = -1;
  state_ = CanLinkState::down;
  last_error_ = std::move(message);
}

CanSendResult SocketCanBus::send(const CanFrame& frame) {
  if (socket_ < 0) return CanSendResult::down;
  ssize_t written = 0;
  std::size_t expected = 0;
  if (fd_) {
    canfd_frame out{};
    out.can_id = frame.id & CAN_SFF_MASK;
    out.len = frame.size;
    out.flags = CANFD_BRS;
    std::copy_n(frame.data.begin(), frame.size, out.data);
    expected = CANFD_MTU;
    written = ::write(socket_, &out, expected);
  } else {
    can_frame out{};
    out.can_id = frame.id & CAN_SFF_MASK;
    out.can_dlc = frame.size;
    std::copy_n(frame.data.begin(), frame.size, out.data);
    expected = CAN_MTU;
    written = ::write(socket_, &out, expected);
  }
  if (written == static_cast<ssize_t>(expected)) return CanSendResult::sent;
  const int error = written < 0 ? errno : EIO;
  if (error == ENOBUFS || error == EAGAIN || error == EWOULDBLOCK) return CanSendResult::queue_full;
  if (interface_gone(error)) {
    close_with("CAN " + interface_ + " went down (" + std::strerror(error) +
               "); reopening when it is back; " + bring_up_hint(interface_));
    return CanSendResult::down;
  }
  ++counters_.send_failures;
  last_error_ = "CAN " + interface_ + ": a frame was refused (" + std::strerror(error) + ")";
  return CanSendResult::refused;
}

std::optional<CanFrame> SocketCanBus::receive() {
  for (int reads = 0; reads < kMaxReadsPerReceive && socket_ >= 0; ++reads) {
    canfd_frame in{};
    const ssize_t n = ::read(socket_, &in, sizeof in);
    if (n < 0) {
      const int error = errno;
      if (error == EAGAIN || error == EWOULDBLOCK || error == EINTR) return std::nullopt;
      close_with("CAN " + interface_ + (interface_gone(error) ? " went down (" : " failed (") +
                 std::strerror(error) + "); reopening when it is back; " +
                 bring_up_hint(interface_));
      return std::nullopt;
    }
    if (n != static_cast<ssize_t>(CAN_MTU) && n != static_cast<ssize_t>(CANFD_MTU)) {
      ++counters_.ignored_frames;
      continue;
    }
    if (in.can_id & CAN_ERR_FLAG) {
      apply_error_frame(in.can_id, in.data);
      continue;
    }
    if (in.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG)) {
      ++counters_.ignored_frames;
      continue;
    }
    CanFrame frame;
    frame.id = in.can_id & CAN_SFF_MASK;
    frame.size = std::min<std::uint8_t>(in.len, 8);
    std::copy_n(in.data, frame.size, frame.data.begin());
    return frame;
  }
  return std::nullopt;
}

void SocketCanBus::apply_error_frame(canid_t id, const std::uint8_t* data) {
  ++counters_.error_frames;
  if (id & CAN_ERR_BUSOFF) {
    if (state_ != CanLinkState::bus_off) ++counters_.bus_off_events;
    state_ = CanLinkState::bus_off;
    last_error_ = "CAN " + interface_ +
                  " is bus-off: its controller saw too many errors and left the bus. It comes "
                  "back by itself only when restart-ms is set (`ip link set " +
                  interface_ +
                  " type can restart-ms 100`); check the bitrate, wiring and termination";
    return;
  }
  if (id & CAN_ERR_RESTARTED) {
    ++counters_.restarts;
    state_ = CanLinkState::error_active;
    return;
  }
  // Until the kernel reports the restart, the controller stays off the bus whatever else the
  // error frames say.
  if (state_ == CanLinkState::bus_off || (id & CAN_ERR_CRTL) == 0) return;
  const std::uint8_t controller = data[1];
  if (controller & CAN_ERR_CRTL_ACTIVE) {
    state_ = CanLinkState::error_active;
  } else if (controller & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) {
    state_ = CanLinkState::error_passive;
  } else if (controller & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) {
    state_ = CanLinkState::error_warning;
  }
}

}  // namespace handgrid::drivers
