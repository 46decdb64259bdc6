// The frames of config/handgrid.dbc: ApplianceState to the frames handgrid sends, and the
// controller's command frames to ControllerCommand. Pure; the DBC is the contract and
// docs/can.md its table.
#pragma once

#include "drivers/can/can_frame.hpp"
#include "drivers/outputs/appliance_state.hpp"

#include <cstdint>

namespace handgrid::drivers {

// Every identifier is id_base plus one of these offsets (the DBC's HandgridIdOffset).
enum class CanFrameOffset : std::uint32_t {
  status = 0x00,
  left_position = 0x01,
  right_position = 0x02,
  left_velocity = 0x03,
  right_velocity = 0x04,
  left_action = 0x05,
  right_action = 0x06,
  command_tracking = 0x10,
  command_reset_steps = 0x11,
  command_select_model = 0x12,
  command_heartbeat = 0x13,
};

inline constexpr std::uint32_t kDefaultCanIdBase = 0x100;  // the identifiers written in the DBC
inline constexpr std::uint32_t kHighestCanFrameOffset = 0x13;
inline constexpr std::uint32_t kHighestCanIdBase = kCanStandardIdMask - kHighestCanFrameOffset;

constexpr std::uint32_t can_id(std::uint32_t id_base, CanFrameOffset offset) {
  return id_base + static_cast<std::uint32_t>(offset);
}

enum class HandSide : std::uint8_t { left, right };

// alive_counter: the status frames sent so far; only its low 4 bits go out.
CanFrame encode_status(const ApplianceState& state, std::uint8_t alive_counter,
                       std::uint32_t id_base);
CanFrame encode_position(const ApplianceState& state, HandSide side, std::uint32_t id_base);
CanFrame encode_velocity(const ApplianceState& state, HandSide side, std::uint32_t id_base);
CanFrame encode_action(const ApplianceState& state, HandSide side, std::uint32_t id_base);

enum class CommandDecoding : std::uint8_t {
  command,        // `command` holds what the controller asked for
  no_op,          // a command frame that asks for nothing (ResetSteps = 0)
  not_a_command,  // some other identifier
  too_short,      // a command identifier with fewer bytes than the DBC gives it
};

struct DecodedCommand {
  CommandDecoding result = CommandDecoding::not_a_command;
  ControllerCommand command;
};

DecodedCommand decode_command(const CanFrame& frame, std::uint32_t id_base);

}  // namespace handgrid::drivers
