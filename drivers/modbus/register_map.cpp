// Encoding of the appliance state into registers, and of register writes into commands.
#include "drivers/modbus/register_map.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace handgrid::drivers::modbus {
namespace {

// Rounds to the nearest integer and saturates, so a runaway estimate reads as the extreme value
// rather than wrapping to the opposite sign.
std::uint16_t saturated_int16(double value) {
  const double clamped = std::clamp(std::round(value), -32768.0, 32767.0);
  return static_cast<std::uint16_t>(static_cast<std::int16_t>(clamped));
}

std::uint16_t saturated_uint16(double value) {
  return static_cast<std::uint16_t>(std::clamp(std::round(value), 0.0, 65535.0));
}

void put_pair(InputRegisters& registers, std::uint16_t address,
              const std::array<std::uint16_t, 2>& words) {
  registers[address] = words[0];
  registers[address + 1] = words[1];
}

void encode_hand(const HandState& hand, std::uint16_t base, InputRegisters& registers) {
  registers[base + hand::flags] = static_cast<std::uint16_t>(
      (hand.valid ? 1u : 0u) | (hand.action_decided ? 2u : 0u) | (hand.one_camera ? 4u : 0u));
  for (std::uint16_t axis = 0; axis < 3; ++axis) {
    registers[base + hand::position_mm + axis] = saturated_int16(hand.position_m[axis] * 1000.0);
    registers[base + hand::velocity_mm_s + axis] =
        saturated_int16(hand.velocity_m_s[axis] * 1000.0);
  }
  registers[base + hand::action] = static_cast<std::uint16_t>(hand.action);
  registers[base + hand::confidence_permille] =
      saturated_uint16(std::clamp(hand.action_confidence, 0.0, 1.0) * 1000.0);
  put_pair(registers, base + hand::steps_completed, uint32_registers(hand.steps_completed));
  registers[base + hand::last_step] = static_cast<std::uint16_t>(hand.last_step);
}

void encode_float_position(const HandState& hand, std::uint16_t base, InputRegisters& registers) {
  for (std::uint16_t axis = 0; axis < 3; ++axis) {
    put_pair(registers, base + 2 * axis,
             float_registers(static_cast<float>(hand.position_m[axis])));
  }
}

}  // namespace

std::array<std::uint16_t, 2> uint32_registers(std::uint32_t value) {
  return {static_cast<std::uint16_t>(value >> 16), static_cast<std::uint16_t>(value & 0xFFFFu)};
}

std::array<std::uint16_t, 2> float_registers(float value) {
  return uint32_registers(std::bit_cast<std::uint32_t>(value));
}

InputRegisters encode_input_registers(const ApplianceState& state, std::uint16_t heartbeat_echo) {
  InputRegisters registers{};
  registers[input::status_word] = static_cast<std::uint16_t>(
      (static_cast<unsigned>(state.health) & 0xFu) | (state.tracking_enabled ? 1u << 4 : 0u) |
      (state.left.valid ? 1u << 5 : 0u) | (state.right.valid ? 1u << 6 : 0u));
  registers[input::fault_bits] = state.fault_bits;
  put_pair(registers, input::frame_counter, uint32_registers(state.frame_counter));
  registers[input::frame_rate_centihz] = saturated_uint16(state.frame_rate_hz * 100.0);
  registers[input::task_model] = state.task_model;
  // Milliseconds modulo 2^32, so the controller can see the hands' age and order.
  const auto t_ms = static_cast<std::uint64_t>(state.t_us / 1000);
  put_pair(registers, input::frame_time_ms, uint32_registers(static_cast<std::uint32_t>(t_ms)));
  registers[input::heartbeat_echo] = heartbeat_echo;
  registers[input::map_version] = kRegisterMapVersion;
  encode_hand(state.left, input::left_hand, registers);
  encode_hand(state.right, input::right_hand, registers);
  encode_float_position(state.left, input::left_position_float, registers);
  encode_float_position(state.right, input::right_position_float, registers);
  return registers;
}

HoldingRegisters holding_registers_from(const ApplianceState& state, std::uint16_t heartbeat_echo) {
  HoldingRegisters registers{};
  registers[holding::heartbeat] = heartbeat_echo;
  registers[holding::tracking_enable] = state.tracking_enabled ? 1 : 0;
  registers[holding::reset_steps] = 0;
  registers[holding::task_model] = state.task_model;
  return registers;
}

Exception decode_holding_write(std::uint16_t address, std::span<const std::uint16_t> values,
                               std::vector<ControllerCommand>& commands) {
  if (values.empty() || address >= holding::count ||
      values.size() > static_cast<std::size_t>(holding::count - address)) {
    return Exception::illegal_data_address;
  }
  // All values are checked before any command is appended: a write is all or nothing.
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto reg = static_cast<std::uint16_t>(address + i);
    if ((reg == holding::tracking_enable || reg == holding::reset_steps) && values[i] > 1) {
      return Exception::illegal_data_value;
    }
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto reg = static_cast<std::uint16_t>(address + i);
    using Kind = ControllerCommand::Kind;
    switch (reg) {
      case holding::heartbeat:
        commands.push_back({Kind::heartbeat, values[i]});
        break;
      case holding::tracking_enable:
        commands.push_back({Kind::set_tracking, values[i]});
        break;
      case holding::reset_steps:
        if (values[i] == 1) commands.push_back({Kind::reset_steps, 0});
        break;
      case holding::task_model:
        commands.push_back({Kind::select_task_model, values[i]});
        break;
      default:
        break;
    }
  }
  return Exception::none;
}

}  // namespace handgrid::drivers::modbus
