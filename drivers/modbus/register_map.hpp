// The Modbus register map (docs/modbus.md is its table): input registers encoding an
// ApplianceState, holding registers the controller writes, decoded into ControllerCommands.
// Pure functions; addresses are 0-based PDU addresses (register number = address + 1).
#pragma once

#include "drivers/outputs/appliance_state.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace handgrid::drivers::modbus {

// Bumped whenever a register moves or changes meaning; appending registers keeps it.
inline constexpr std::uint16_t kRegisterMapVersion = 1;

// Input registers (function 04).
namespace input {
inline constexpr std::uint16_t status_word = 0;         // bits 0-3 Health, 4 tracking enabled,
                                                        // 5 left valid, 6 right valid
inline constexpr std::uint16_t fault_bits = 1;          // FaultBit values
inline constexpr std::uint16_t frame_counter = 2;       // uint32, high word first
inline constexpr std::uint16_t frame_rate_centihz = 4;  // 0.01 Hz
inline constexpr std::uint16_t task_model = 5;
inline constexpr std::uint16_t frame_time_ms = 6;   // uint32, high word first, wraps
inline constexpr std::uint16_t heartbeat_echo = 8;  // last value written to the heartbeat
inline constexpr std::uint16_t map_version = 9;
inline constexpr std::uint16_t left_hand = 16;  // a hand block, see hand::
inline constexpr std::uint16_t right_hand = 32;
inline constexpr std::uint16_t left_position_float = 48;   // x, y, z float32 m, high word first
inline constexpr std::uint16_t right_position_float = 54;  // x, y, z float32 m, high word first
inline constexpr std::uint16_t count = 60;
}  // namespace input

// Offsets inside a hand block.
namespace hand {
inline constexpr std::uint16_t flags = 0;  // bit 0 valid, bit 1 action decided, bit 2 one camera
inline constexpr std::uint16_t position_mm = 1;    // x, y, z int16
inline constexpr std::uint16_t velocity_mm_s = 4;  // x, y, z int16, saturated
inline constexpr std::uint16_t action = 7;         // Action code, when decided
inline constexpr std::uint16_t confidence_permille = 8;
inline constexpr std::uint16_t steps_completed = 9;  // uint32, high word first
inline constexpr std::uint16_t last_step = 11;       // Action code
}  // namespace hand

// Holding registers (functions 03, 06, 16, 23).
namespace holding {
inline constexpr std::uint16_t heartbeat = 0;        // any value; every write counts as alive
inline constexpr std::uint16_t tracking_enable = 1;  // 0 disables, 1 enables
inline constexpr std::uint16_t reset_steps = 2;      // write 1 to clear the step counters
inline constexpr std::uint16_t task_model = 3;       // index of the task model to use
inline constexpr std::uint16_t count = 4;
}  // namespace holding

using InputRegisters = std::array<std::uint16_t, input::count>;
using HoldingRegisters = std::array<std::uint16_t, holding::count>;

// Modbus exception codes this map answers with.
enum class Exception : std::uint8_t {
  none = 0,
  illegal_function = 1,
  illegal_data_address = 2,
  illegal_data_value = 3,
};

// A 32-bit value as two registers, high word first ("big-endian word order", ABCD).
std::array<std::uint16_t, 2> float_registers(float value);
std::array<std::uint16_t, 2> uint32_registers(std::uint32_t value);

InputRegisters encode_input_registers(const ApplianceState& state, std::uint16_t heartbeat_echo);

// What a read of the holding registers returns: the effective state, not the last write (a
// command the daemon refused or has not yet applied reads back as the state it is in).
HoldingRegisters holding_registers_from(const ApplianceState& state, std::uint16_t heartbeat_echo);

// Checks a write of `values` starting at holding register `address` and appends the commands
// it asks for, in address order. On an exception nothing is appended.
Exception decode_holding_write(std::uint16_t address, std::span<const std::uint16_t> values,
                               std::vector<ControllerCommand>& commands);

}  // namespace handgrid::drivers::modbus
