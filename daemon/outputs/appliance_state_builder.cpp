// A disabled tracker hides the hands; steps count from the last reset.
#include "daemon/outputs/appliance_state_builder.hpp"

namespace handgrid::daemon {
namespace {

void copy_hand(const HandSnapshot& from, std::uint64_t steps_at_reset, bool tracking_enabled,
               drivers::HandState& to) {
  // A disabled tracker reports no hands, so a robot cannot act on stale positions.
  to.valid = tracking_enabled && from.valid;
  to.one_camera = to.valid && from.one_camera;
  for (int axis = 0; axis < 3; ++axis) {
    to.position_m[axis] = from.position_m[axis];
    to.velocity_m_s[axis] = from.velocity_m_s[axis];
  }
  to.action_decided = from.recognition.decided;
  to.action = from.recognition.action;
  to.action_confidence = from.recognition.confidence;
  const std::uint64_t steps = from.recognition.steps_completed > steps_at_reset
                                  ? from.recognition.steps_completed - steps_at_reset
                                  : 0;
  to.steps_completed = static_cast<std::uint32_t>(steps);
  to.last_step = steps > 0 ? from.recognition.last_step : Action::idle;
}

}  // namespace

drivers::ApplianceState appliance_state_from(const PipelineSnapshot& snapshot,
                                             const OutputsCondition& condition,
                                             const HealthReport& health) {
  drivers::ApplianceState state;
  state.tracking_enabled = condition.tracking_enabled;
  state.frame_counter = static_cast<std::uint32_t>(snapshot.pairs_processed);
  state.frame_rate_hz = snapshot.fps;
  state.t_us = snapshot.t_us;
  state.task_model = condition.task_model;
  copy_hand(snapshot.left, condition.left_steps_at_reset, condition.tracking_enabled, state.left);
  copy_hand(snapshot.right, condition.right_steps_at_reset, condition.tracking_enabled,
            state.right);
  state.health = health.health;
  state.fault_bits = health.fault_bits;
  return state;
}

}  // namespace handgrid::daemon
