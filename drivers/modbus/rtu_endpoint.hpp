// Modbus RTU slave on a serial port (RS-485 or RS-232): one master on the line, so one thread
// receives a frame at a time through libmodbus (which keeps RTU's inter-character timing) and
// answers it. A port that fails (USB adapter unplugged) is reopened every second.
#pragma once

#include "drivers/modbus/served_state.hpp"

#include <modbus/modbus.h>

#include <atomic>
#include <thread>

namespace handgrid::drivers::modbus {

class RtuEndpoint {
 public:
  RtuEndpoint(const RtuOptions& options, ServedState& served);
  ~RtuEndpoint();
  RtuEndpoint(const RtuEndpoint&) = delete;
  RtuEndpoint& operator=(const RtuEndpoint&) = delete;

  void start();  // opens the port (throws ModbusError), then serves in its thread
  void stop();

 private:
  void open_port();  // throws ModbusError
  void close_port();
  void serve();

  RtuOptions options_;
  ServedState& served_;
  modbus_t* ctx_ = nullptr;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace handgrid::drivers::modbus
