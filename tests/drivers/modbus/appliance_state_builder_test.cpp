// The daemon's ApplianceState from a pipeline snapshot, the controller's commands' effects and
// the health state machine's verdict.
#include "daemon/outputs/appliance_state_builder.hpp"

#include <gtest/gtest.h>

namespace handgrid::daemon {
namespace {

PipelineSnapshot tracked_snapshot() {
  PipelineSnapshot s;
  s.pairs_processed = 120;
  s.t_us = 2'000'000;
  s.fps = 60;
  s.left.valid = true;
  s.left.position_m[0] = 0.7;
  s.left.recognition.decided = true;
  s.left.recognition.action = Action::assemble;
  s.left.recognition.steps_completed = 5;
  s.left.recognition.last_step = Action::reach_bolt;
  s.right.valid = true;
  return s;
}

HealthReport running() { return {drivers::Health::running, 0, ""}; }

TEST(ApplianceStateBuilder, CopiesTheHandsAndTheHealthVerdict) {
  const OutputsCondition condition;
  const auto state = appliance_state_from(tracked_snapshot(), condition, running());
  EXPECT_EQ(state.health, drivers::Health::running);
  EXPECT_EQ(state.fault_bits, 0);
  EXPECT_EQ(state.frame_counter, 120u);
  EXPECT_TRUE(state.left.valid);
  EXPECT_EQ(state.left.position_m[0], 0.7);
  EXPECT_EQ(state.left.action, Action::assemble);
  EXPECT_EQ(state.left.steps_completed, 5u);

  const HealthReport fault{drivers::Health::fault,
                           drivers::fault_heartbeat_lost | drivers::fault_output, "x"};
  const auto faulted = appliance_state_from(tracked_snapshot(), condition, fault);
  EXPECT_EQ(faulted.health, drivers::Health::fault);
  EXPECT_EQ(faulted.fault_bits, drivers::fault_heartbeat_lost | drivers::fault_output);
}

TEST(ApplianceStateBuilder, DisabledTrackingReportsNoHands) {
  OutputsCondition condition;
  condition.tracking_enabled = false;
  const auto state = appliance_state_from(tracked_snapshot(), condition, running());
  EXPECT_FALSE(state.tracking_enabled);
  EXPECT_FALSE(state.left.valid);
  EXPECT_FALSE(state.right.valid);
}

TEST(ApplianceStateBuilder, StepsCountFromTheLastReset) {
  OutputsCondition condition;
  condition.left_steps_at_reset = 5;
  auto state = appliance_state_from(tracked_snapshot(), condition, running());
  EXPECT_EQ(state.left.steps_completed, 0u);
  EXPECT_EQ(state.left.last_step, Action::idle);
  condition.left_steps_at_reset = 3;
  state = appliance_state_from(tracked_snapshot(), condition, running());
  EXPECT_EQ(state.left.steps_completed, 2u);
  EXPECT_EQ(state.left.last_step, Action::reach_bolt);
}

}  // namespace
}  // namespace handgrid::daemon
