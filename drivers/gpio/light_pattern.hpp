// What the status lights show for an appliance state: a pure table from ApplianceState and the
// time since the pattern began to the lamps that are lit (docs/lights.md is the same table).
#pragma once

#include "drivers/outputs/appliance_state.hpp"

#include <cstdint>

namespace handgrid::drivers {

// The two kinds of light a board can carry.
enum class LightKind : std::uint8_t {
  stack,  // three lamps: green, amber, red
  rgb,    // one lamp with red, green and blue channels
};

// One pattern per thing the worker or integrator needs to tell apart at a glance.
enum class LightPattern : std::uint8_t {
  booting,          // configured, cameras not yet delivering
  both_hands,       // running, both hands tracked
  fewer_hands,      // running, one hand or none in view
  degraded,         // tracking with less (one camera, an output down)
  fault_tracking,   // not tracking: a camera lost, tracking stalled, or any other fault
  fault_output,     // an output failed (CAN bus-off, Modbus port)
  fault_heartbeat,  // the robot controller stopped writing its heartbeat
  off,              // stopping, and the safe state: every lamp dark
};

// Which lamps are lit. A stack light uses green, amber and red; an RGB light uses red, green
// and blue as its channels (amber is not a channel; the RGB table mixes red and green instead).
struct LampLevels {
  bool green = false;
  bool amber = false;
  bool red = false;
  bool blue = false;
  bool operator==(const LampLevels&) const = default;
};

// Full cycle of the two blink rates, half on and half off, the on half first.
struct BlinkPeriods {
  std::int64_t slow_ms = 1000;
  std::int64_t fast_ms = 250;
};

// The pattern for a state. Within a fault several causes may be set; the one the worker can act
// on first wins: not tracking, then a failed output, then the lost heartbeat.
LightPattern pattern_for(const ApplianceState& state);

// The lamps lit `since_pattern_ms` after the pattern began (blinks start with their on half).
LampLevels lamp_levels(LightKind kind, LightPattern pattern, std::int64_t since_pattern_ms,
                       const BlinkPeriods& blink);

}  // namespace handgrid::drivers
