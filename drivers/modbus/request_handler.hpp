// Answers one complete request frame (ADU) through libmodbus: checks it, refreshes the
// register tables from the published state, replies, and delivers the commands of a write.
// One per endpoint thread; not thread-safe.
#pragma once

#include "drivers/modbus/served_state.hpp"

#include <modbus/modbus.h>

#include <cstdint>

namespace handgrid::drivers::modbus {

class RequestHandler {
 public:
  // checksum_length: bytes after the PDU (2 for RTU's CRC, 0 for TCP).
  RequestHandler(ServedState& served, int checksum_length);
  ~RequestHandler();
  RequestHandler(const RequestHandler&) = delete;
  RequestHandler& operator=(const RequestHandler&) = delete;

  // `ctx` must be set up to send to the requesting client. `broadcast` requests (RTU address 0)
  // are executed but never answered. Returns false when the reply could not be sent.
  bool handle(modbus_t* ctx, const std::uint8_t* adu, int adu_length, bool may_write,
              bool broadcast);

 private:
  ServedState& served_;
  int checksum_length_;
  modbus_mapping_t* mapping_;
};

}  // namespace handgrid::drivers::modbus
