// Validation of a request PDU (function code and data, without the MBAP header or the RTU
// address and CRC) against the protocol limits and the register map, before libmodbus answers
// it: every malformed or out-of-range request gets its exception code here, so the reply code
// only ever sees well-formed requests it can serve.
#pragma once

#include "drivers/modbus/register_map.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace handgrid::drivers::modbus {

namespace function {
inline constexpr std::uint8_t read_holding_registers = 0x03;
inline constexpr std::uint8_t read_input_registers = 0x04;
inline constexpr std::uint8_t write_single_register = 0x06;
inline constexpr std::uint8_t write_multiple_registers = 0x10;
inline constexpr std::uint8_t read_write_multiple_registers = 0x17;
}  // namespace function

struct CheckedRequest {
  Exception exception = Exception::none;  // none: serve it
  std::uint8_t function = 0;
  bool writes = false;  // changes holding registers (refused unless the client may write)
  // The commands the write asks for; empty for reads and on an exception.
  std::vector<ControllerCommand> commands;
};

// `may_write` false refuses every writing function with illegal_function before anything else
// is looked at, so a refused client learns nothing about the map from its writes.
CheckedRequest check_request(std::span<const std::uint8_t> pdu, bool may_write);

}  // namespace handgrid::drivers::modbus
