#include "daemon/systemd/service_notifier.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>

namespace handgrid::daemon {

ServiceNotifier::ServiceNotifier() {
  const char* socket_name = std::getenv("NOTIFY_SOCKET");
  if (socket_name == nullptr || socket_name[0] == '\0') return;
  address_ = socket_name;
  if (address_.size() >= sizeof(sockaddr_un::sun_path)) return;
  if (address_[0] != '/' && address_[0] != '@') return;
  fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);

  const char* usec = std::getenv("WATCHDOG_USEC");
  const char* pid = std::getenv("WATCHDOG_PID");
  // WATCHDOG_PID names the process the watchdog is meant for; a child that inherited the
  // environment must not feed it.
  const bool for_us = pid == nullptr || std::strtol(pid, nullptr, 10) == ::getpid();
  if (usec != nullptr && for_us) watchdog_usec_ = std::strtoll(usec, nullptr, 10);
  if (watchdog_usec_ < 0) watchdog_usec_ = 0;
}

ServiceNotifier::~ServiceNotifier() {
  if (fd_ >= 0) ::close(fd_);
}

bool ServiceNotifier::send(const std::string& message) {
  if (fd_ < 0) return false;
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, address_.data(), address_.size());
  socklen_t length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + address_.size());
  if (address_[0] == '@') {
    addr.sun_path[0] = '\0';
  } else {
    length += 1;  // the path's terminating NUL
  }
  // Never wait: the frame loop's thread sends, and a receiver that stops reading (its queue
  // holds net.unix.max_dgram_qlen datagrams) would otherwise stall it. A message that does not
  // fit is lost; a lost WATCHDOG=1 is sent again on the next frame.
  const ssize_t sent = ::sendto(fd_, message.data(), message.size(), MSG_NOSIGNAL | MSG_DONTWAIT,
                                reinterpret_cast<const sockaddr*>(&addr), length);
  return sent == static_cast<ssize_t>(message.size());
}

void ServiceNotifier::ready() { send("READY=1"); }

void ServiceNotifier::stopping() { send("STOPPING=1"); }

void ServiceNotifier::status(const std::string& line) { send("STATUS=" + line); }

void ServiceNotifier::watchdog(std::int64_t now_us) {
  if (watchdog_usec_ == 0 || fd_ < 0) return;
  if (last_watchdog_us_ != 0 && now_us - last_watchdog_us_ < watchdog_usec_ / 2) return;
  if (send("WATCHDOG=1")) last_watchdog_us_ = now_us;
}

}  // namespace handgrid::daemon
