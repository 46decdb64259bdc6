// What every output (Modbus, CAN, status lights, console) reports, and what the robot controller
// can ask of the appliance. The daemon fills an ApplianceState from the tracking loop's published
// snapshot and its health state machine; outputs only read copies of it, so a slow or broken
// output can never hold up the tracking loop.
#pragma once

#include "algorithms/core/action.hpp"

#include <array>
#include <cstdint>

namespace handgrid::drivers {

// The appliance's overall state, as the lights and the status word show it.
enum class Health : std::uint8_t {
  booting,   // configured, cameras not yet delivering
  running,   // both cameras delivering, outputs healthy
  degraded,  // still tracking, with less: one camera, an output down
  fault,     // not tracking, or the controller link is lost: the robot must not rely on us
  stopping,  // shutting down; outputs go to their safe state
};

// Why the appliance is degraded or in fault; several may be set. The values are part of the
// Modbus register map and the CAN status frame (docs/modbus.md, config/handgrid.dbc): append
// only, never renumber.
enum FaultBit : std::uint16_t {
  fault_camera_lost = 1u << 0,        // a camera vanished or stalled
  fault_camera_degraded = 1u << 1,    // a camera delivers, but drops or mis-pairs frames
  fault_tracking_stalled = 1u << 2,   // no frame pair tracked within the stall timeout
  fault_heartbeat_lost = 1u << 3,     // the controller stopped writing its heartbeat
  fault_output = 1u << 4,             // an output (CAN bus-off, Modbus port) failed
  fault_recognition_off = 1u << 5,    // recognition disabled or its model failed to load
  fault_tracking_disabled = 1u << 6,  // the controller disabled tracking
  fault_config = 1u << 7,  // the configuration was rejected; running on the last good one
};

struct HandState {
  bool valid = false;  // tracked in this frame pair
  std::array<double, 3> position_m{0, 0, 0};
  std::array<double, 3> velocity_m_s{0, 0, 0};
  bool action_decided = false;  // false until the recogniser has decided a first frame
  Action action = Action::idle;
  double action_confidence = 0;  // 0..1
  std::uint32_t steps_completed = 0;
  Action last_step = Action::idle;
  // Position and velocity from one camera (the other lost): the distance along that camera's
  // line of sight is held from the last two-camera depth, not measured.
  bool one_camera = false;
};

struct ApplianceState {
  Health health = Health::booting;
  std::uint16_t fault_bits = 0;
  bool tracking_enabled = true;
  std::uint32_t frame_counter = 0;  // frame pairs tracked since start; wraps
  double frame_rate_hz = 0;
  std::int64_t t_us = 0;         // capture time of the frame pair the hands come from
  std::uint16_t task_model = 0;  // index of the selected task model
  HandState left;
  HandState right;
};

// A request from the robot controller (Modbus holding registers, CAN command frames).
struct ControllerCommand {
  enum class Kind : std::uint8_t {
    set_tracking,       // value 0 disables, anything else enables
    reset_steps,        // clear both hands' step counters
    select_task_model,  // value: model index
    heartbeat,          // value: the controller's counter; any write counts as alive
  };
  Kind kind = Kind::heartbeat;
  std::uint32_t value = 0;
};

// Where outputs deliver controller commands. Called from the output's own thread; the
// implementation must not block (queue the command and return).
class ControllerCommandSink {
 public:
  virtual ~ControllerCommandSink() = default;
  virtual void submit(const ControllerCommand& command) = 0;
};

}  // namespace handgrid::drivers
