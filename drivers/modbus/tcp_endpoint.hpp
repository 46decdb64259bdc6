// Modbus TCP for several clients at once: one thread polls the listening socket and every
// client socket, reads frames byte by byte as they arrive (non-blocking), and answers each
// complete frame at once; a client that is silent or stops mid-frame only ever holds its own
// connection, which the idle timeout closes.
#pragma once

#include "drivers/modbus/client_allowlist.hpp"
#include "drivers/modbus/served_state.hpp"

#include <atomic>
#include <cstdint>
#include <thread>

namespace handgrid::drivers::modbus {

class TcpEndpoint {
 public:
  TcpEndpoint(const TcpOptions& options, ServedState& served);
  ~TcpEndpoint();
  TcpEndpoint(const TcpEndpoint&) = delete;
  TcpEndpoint& operator=(const TcpEndpoint&) = delete;

  void start();  // binds and listens (throws ModbusError), then serves in its thread
  void stop();
  std::uint16_t port() const { return bound_port_; }

 private:
  void serve();

  TcpOptions options_;
  ClientAllowlist allowlist_;
  ServedState& served_;
  int listen_fd_ = -1;
  int wake_fd_ = -1;
  std::uint16_t bound_port_ = 0;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace handgrid::drivers::modbus
