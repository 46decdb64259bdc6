// Encoding and decoding of config/handgrid.dbc's frames. Every signal is little-endian (Intel)
// at a byte or bit position the DBC gives; values outside a signal's range saturate.
#include "drivers/can/can_frame_codec.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::drivers {
namespace {

// Rounds to the nearest step and saturates to [lo, hi]; a NaN (a tracker that lost the plot)
// becomes 0 rather than an arbitrary bit pattern.
long saturate(double value, long lo, long hi) {
  if (std::isnan(value)) return 0;
  const double clamped = std::clamp(value, static_cast<double>(lo), static_cast<double>(hi));
  return std::lround(clamped);
}

void put_u16(CanFrame& frame, std::size_t byte, std::uint16_t value) {
  frame.data[byte] = static_cast<std::uint8_t>(value & 0xFF);
  frame.data[byte + 1] = static_cast<std::uint8_t>(value >> 8);
}

void put_u32(CanFrame& frame, std::size_t byte, std::uint32_t value) {
  put_u16(frame, byte, static_cast<std::uint16_t>(value & 0xFFFF));
  put_u16(frame, byte + 2, static_cast<std::uint16_t>(value >> 16));
}

void put_s16(CanFrame& frame, std::size_t byte, double value) {
  const long v = saturate(value, -32768, 32767);
  put_u16(frame, byte, static_cast<std::uint16_t>(static_cast<std::int16_t>(v)));
}

std::uint16_t get_u16(const CanFrame& frame, std::size_t byte) {
  return static_cast<std::uint16_t>(frame.data[byte] | (frame.data[byte + 1] << 8));
}

const HandState& hand(const ApplianceState& state, HandSide side) {
  return side == HandSide::left ? state.left : state.right;
}

CanFrame frame_of(std::uint32_t id_base, CanFrameOffset offset, std::uint8_t size) {
  CanFrame frame;
  frame.id = can_id(id_base, offset);
  frame.size = size;
  return frame;
}

// Position and velocity frames share one layout: x, y, z as signed 16-bit at bytes 0, 2, 4 in
// units of 1 mm (or mm/s), the valid flag at bit 48, the one-camera flag at bit 49, the frame
// counter's low byte at byte 7.
CanFrame encode_motion(const HandState& hand, const std::array<double, 3>& vector_m,
                       std::uint32_t frame_counter, CanFrameOffset offset, std::uint32_t id_base) {
  CanFrame frame = frame_of(id_base, offset, 8);
  for (std::size_t axis = 0; axis < 3; ++axis) put_s16(frame, 2 * axis, vector_m[axis] * 1000.0);
  frame.data[6] =
      static_cast<std::uint8_t>((hand.valid ? 0x01 : 0x00) | (hand.one_camera ? 0x02 : 0x00));
  frame.data[7] = static_cast<std::uint8_t>(frame_counter & 0xFF);
  return frame;
}

}  // namespace

CanFrame encode_status(const ApplianceState& state, std::uint8_t alive_counter,
                       std::uint32_t id_base) {
  CanFrame frame = frame_of(id_base, CanFrameOffset::status, 8);
  frame.data[0] = static_cast<std::uint8_t>(state.health);
  frame.data[1] = static_cast<std::uint8_t>(
      (state.tracking_enabled ? 0x01 : 0x00) | (state.left.valid ? 0x02 : 0x00) |
      (state.right.valid ? 0x04 : 0x00) | ((alive_counter & 0x0F) << 4));
  put_u16(frame, 2, state.fault_bits);
  put_u16(frame, 4, static_cast<std::uint16_t>(state.frame_counter & 0xFFFF));
  frame.data[6] = static_cast<std::uint8_t>(saturate(state.frame_rate_hz * 2.0, 0, 255));
  frame.data[7] = static_cast<std::uint8_t>(std::min<std::uint16_t>(state.task_model, 255));
  return frame;
}

CanFrame encode_position(const ApplianceState& state, HandSide side, std::uint32_t id_base) {
  const HandState& h = hand(state, side);
  return encode_motion(
      h, h.position_m, state.frame_counter,
      side == HandSide::left ? CanFrameOffset::left_position : CanFrameOffset::right_position,
      id_base);
}

CanFrame encode_velocity(const ApplianceState& state, HandSide side, std::uint32_t id_base) {
  const HandState& h = hand(state, side);
  return encode_motion(
      h, h.velocity_m_s, state.frame_counter,
      side == HandSide::left ? CanFrameOffset::left_velocity : CanFrameOffset::right_velocity,
      id_base);
}

CanFrame encode_action(const ApplianceState& state, HandSide side, std::uint32_t id_base) {
  const HandState& h = hand(state, side);
  CanFrame frame = frame_of(
      id_base, side == HandSide::left ? CanFrameOffset::left_action : CanFrameOffset::right_action,
      8);
  frame.data[0] = static_cast<std::uint8_t>(h.action);
  frame.data[1] = h.action_decided ? 0x01 : 0x00;
  frame.data[2] = static_cast<std::uint8_t>(saturate(h.action_confidence * 100.0, 0, 100));
  frame.data[3] = static_cast<std::uint8_t>(h.last_step);
  put_u32(frame, 4, h.steps_completed);
  return frame;
}

DecodedCommand decode_command(const CanFrame& frame, std::uint32_t id_base) {
  DecodedCommand decoded;
  if (frame.id < id_base) return decoded;
  using Kind = ControllerCommand::Kind;
  const auto offset = static_cast<CanFrameOffset>(frame.id - id_base);
  std::uint8_t needed = 0;
  switch (offset) {
    case CanFrameOffset::command_tracking:
    case CanFrameOffset::command_reset_steps:
    case CanFrameOffset::command_select_model:
      needed = 1;
      break;
    case CanFrameOffset::command_heartbeat:
      needed = 2;
      break;
    default:
      return decoded;
  }
  if (frame.size < needed) {
    decoded.result = CommandDecoding::too_short;
    return decoded;
  }
  decoded.result = CommandDecoding::command;
  switch (offset) {
    case CanFrameOffset::command_tracking:
      decoded.command = {Kind::set_tracking, frame.data[0] & 0x01u};
      break;
    case CanFrameOffset::command_reset_steps:
      if ((frame.data[0] & 0x01) == 0) decoded.result = CommandDecoding::no_op;
      decoded.command = {Kind::reset_steps, 0};
      break;
    case CanFrameOffset::command_select_model:
      decoded.command = {Kind::select_task_model, frame.data[0]};
      break;
    default:
      decoded.command = {Kind::heartbeat, get_u16(frame, 0)};
      break;
  }
  return decoded;
}

}  // namespace handgrid::drivers
