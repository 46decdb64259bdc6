// One appliance state with every register value worked out by hand, shared by the unit tests
// of the map and the tests against real Modbus masters.
#pragma once

#include "drivers/outputs/appliance_state.hpp"

#include <cstdint>
#include <map>

namespace handgrid::drivers::modbus {

ApplianceState known_state();
// Input register PDU address -> value for known_state() with heartbeat echo 77; every address
// of the map that is not listed reads 0.
const std::map<std::uint16_t, std::uint16_t>& known_input_registers();
inline constexpr std::uint16_t kKnownHeartbeatEcho = 77;

}  // namespace handgrid::drivers::modbus
