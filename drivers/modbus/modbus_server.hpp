// The appliance as a Modbus server for the robot controller: Modbus TCP for several clients at
// once and/or an RTU slave on a serial port (RS-485), both serving the register map of
// register_map.hpp from the latest published ApplianceState. publish() only copies the state,
// so the caller never waits on a client; the servers run in their own threads.
#pragma once

#include "drivers/outputs/appliance_state.hpp"

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace handgrid::drivers::modbus {

struct TcpOptions {
  bool enabled = false;
  std::string address = "0.0.0.0";  // IPv4 address to listen on
  std::uint16_t port = 502;         // 0 lets the kernel choose (tests); see ModbusServer::tcp_port
  std::int64_t idle_timeout_us = 60'000'000;  // a client silent or mid-frame this long is closed
  int max_clients = 8;
  std::vector<std::string> write_allowlist;  // IPv4 addresses or networks that may write
};

enum class Parity : char { none = 'N', even = 'E', odd = 'O' };

struct RtuOptions {
  bool enabled = false;
  std::string device = "/dev/ttyS1";
  int baud = 19200;
  Parity parity = Parity::even;
  int stop_bits = 1;
  int slave_id = 1;
  bool rs485 = false;        // ask the UART driver to drive the transceiver's direction (RTS)
  bool allow_writes = true;  // the serial line is wired to the controller alone
};

struct ServerOptions {
  TcpOptions tcp;
  RtuOptions rtu;
  std::int64_t heartbeat_timeout_us = 2'000'000;  // 0: the heartbeat is not monitored
};

struct ServerCounters {
  std::uint64_t requests = 0;        // answered normally
  std::uint64_t exceptions = 0;      // answered with an exception (refused writes included)
  std::uint64_t refused_writes = 0;  // writes from a client that may not write
  std::uint64_t clients_accepted = 0;
  std::uint64_t clients_rejected = 0;  // over max_clients
  std::uint64_t clients_idle_closed = 0;
  std::uint64_t malformed_frames = 0;  // bad MBAP header, bad CRC: the frame or client dropped
  bool rtu_port_failed = false;        // the serial port went away; reopened every second
};

// Thrown by start() with the endpoint and what to check.
class ModbusError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ModbusServer {
 public:
  virtual ~ModbusServer() = default;
  // Opens the enabled endpoints and starts serving; throws ModbusError when one cannot open.
  virtual void start() = 0;
  virtual void stop() = 0;
  // Takes a copy of the state every later request is answered from.
  virtual void publish(const ApplianceState& state) = 0;
  // True when the controller wrote a heartbeat once and then stopped for the timeout.
  virtual bool heartbeat_lost() const = 0;
  virtual ServerCounters counters() const = 0;
  // The TCP port listened on, once started (the kernel's choice when the options said 0).
  virtual std::uint16_t tcp_port() const = 0;
};

// Commands written by the controller go to `commands`, from the servers' threads.
std::unique_ptr<ModbusServer> make_modbus_server(const ServerOptions& options,
                                                 ControllerCommandSink& commands);

}  // namespace handgrid::drivers::modbus
