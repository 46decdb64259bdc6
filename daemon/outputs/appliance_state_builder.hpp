// From the tracking loop's snapshot, the controller's commands and the health state machine's
// verdict to the ApplianceState every output reports. Pure.
#pragma once

#include "daemon/health/health_monitor.hpp"
#include "daemon/pipeline/pipeline_snapshot.hpp"
#include "drivers/outputs/appliance_state.hpp"

#include <cstdint>

namespace handgrid::daemon {

struct OutputsCondition {
  bool tracking_enabled = true;  // the controller's choice
  std::uint16_t task_model = 0;
  // Step counts at the controller's (or the console's) last reset; the outputs report the
  // steps since.
  std::uint64_t left_steps_at_reset = 0;
  std::uint64_t right_steps_at_reset = 0;
};

// Health and fault bits are the HealthMonitor's, so the lights, Modbus, CAN and the console all
// show one verdict.
drivers::ApplianceState appliance_state_from(const PipelineSnapshot& snapshot,
                                             const OutputsCondition& condition,
                                             const HealthReport& health);

}  // namespace handgrid::daemon
