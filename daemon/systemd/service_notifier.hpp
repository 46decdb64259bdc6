// systemd's notification protocol (sd_notify(3)), spoken directly: one datagram per message on
// the AF_UNIX socket named by $NOTIFY_SOCKET. READY=1 once cameras and outputs are open,
// WATCHDOG=1 from the frame loop itself (so a stalled loop is what gets the service restarted),
// STATUS= lines with the state and frame rate, STOPPING=1 on the way out. Without
// $NOTIFY_SOCKET (not started by systemd) every call does nothing.
#pragma once

#include <cstdint>
#include <string>

namespace handgrid::daemon {

class ServiceNotifier {
 public:
  // Reads NOTIFY_SOCKET, WATCHDOG_USEC and WATCHDOG_PID from the environment.
  ServiceNotifier();
  ~ServiceNotifier();
  ServiceNotifier(const ServiceNotifier&) = delete;
  ServiceNotifier& operator=(const ServiceNotifier&) = delete;

  bool enabled() const { return fd_ >= 0; }
  // The watchdog period systemd asked for (WatchdogSec=), 0 when it asked for none.
  std::int64_t watchdog_usec() const { return watchdog_usec_; }

  void ready();
  void stopping();
  void status(const std::string& line);
  // Sends WATCHDOG=1 when at least half the watchdog period passed since the last one (the
  // interval sd_watchdog_enabled(3) recommends), so the frame loop can call it every frame.
  void watchdog(std::int64_t now_us);

  // Sends one raw notification; false when it could not be delivered.
  bool send(const std::string& message);

 private:
  int fd_ = -1;
  std::string address_;  // socket path; a leading '@' is the abstract namespace
  std::int64_t watchdog_usec_ = 0;
  std::int64_t last_watchdog_us_ = 0;
};

}  // namespace handgrid::daemon
