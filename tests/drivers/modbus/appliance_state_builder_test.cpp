// The daemon's ApplianceState from a pipeline snapshot: health, fault bits, the controller's
// commands' effects.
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

TEST(ApplianceStateBuilder, BootingUntilTheFirstPairThenRunning) {
  const OutputsCondition condition;
  EXPECT_EQ(appliance_state_from(PipelineSnapshot{}, condition).health, drivers::Health::booting);
  const auto state = appliance_state_from(tracked_snapshot(), condition);
  EXPECT_EQ(state.health, drivers::Health::running);
  EXPECT_EQ(state.fault_bits, 0);
  EXPECT_EQ(state.frame_counter, 120u);
  EXPECT_TRUE(state.left.valid);
  EXPECT_EQ(state.left.position_m[0], 0.7);
  EXPECT_EQ(state.left.action, Action::assemble);
  EXPECT_EQ(state.left.steps_completed, 5u);
}

TEST(ApplianceStateBuilder, DisabledTrackingIsAFaultWithoutHands) {
  OutputsCondition condition;
  condition.tracking_enabled = false;
  const auto state = appliance_state_from(tracked_snapshot(), condition);
  EXPECT_EQ(state.health, drivers::Health::fault);
  EXPECT_EQ(state.fault_bits, drivers::fault_tracking_disabled);
  EXPECT_FALSE(state.tracking_enabled);
  EXPECT_FALSE(state.left.valid);
  EXPECT_FALSE(state.right.valid);
}

TEST(ApplianceStateBuilder, StepsCountFromTheLastReset) {
  OutputsCondition condition;
  condition.left_steps_at_reset = 5;
  auto state = appliance_state_from(tracked_snapshot(), condition);
  EXPECT_EQ(state.left.steps_completed, 0u);
  EXPECT_EQ(state.left.last_step, Action::idle);
  condition.left_steps_at_reset = 3;
  state = appliance_state_from(tracked_snapshot(), condition);
  EXPECT_EQ(state.left.steps_completed, 2u);
  EXPECT_EQ(state.left.last_step, Action::reach_bolt);
}

TEST(ApplianceStateBuilder, FaultsAndDegradations) {
  OutputsCondition condition;
  condition.heartbeat_lost = true;
  auto state = appliance_state_from(tracked_snapshot(), condition);
  EXPECT_EQ(state.health, drivers::Health::fault);
  EXPECT_EQ(state.fault_bits, drivers::fault_heartbeat_lost);

  condition = {};
  condition.recognition_running = false;
  state = appliance_state_from(tracked_snapshot(), condition);
  EXPECT_EQ(state.health, drivers::Health::degraded);
  EXPECT_EQ(state.fault_bits, drivers::fault_recognition_off);
  // Recognition switched off in the configuration: reported, but not a degradation.
  condition.recognition_expected = false;
  EXPECT_EQ(appliance_state_from(tracked_snapshot(), condition).health, drivers::Health::running);

  condition = {};
  condition.output_failed = true;
  condition.camera_degraded = true;
  state = appliance_state_from(tracked_snapshot(), condition);
  EXPECT_EQ(state.health, drivers::Health::degraded);
  EXPECT_EQ(state.fault_bits, drivers::fault_output | drivers::fault_camera_degraded);

  condition = {};
  condition.tracking_stalled = true;
  EXPECT_EQ(appliance_state_from(tracked_snapshot(), condition).health, drivers::Health::fault);
  condition.stopping = true;
  EXPECT_EQ(appliance_state_from(tracked_snapshot(), condition).health, drivers::Health::stopping);
}

}  // namespace
}  // namespace handgrid::daemon
