// From the tracking loop's snapshot and what the outputs runner knows (controller commands,
// output faults, timing) to the ApplianceState every output reports. Pure.
#pragma once

#include "daemon/pipeline/pipeline_snapshot.hpp"
#include "drivers/outputs/appliance_state.hpp"

#include <cstdint>

namespace handgrid::daemon {

struct OutputsCondition {
  bool tracking_enabled = true;  // the controller's choice
  std::uint16_t task_model = 0;
  // Step counts at the controller's last reset; the outputs report the steps since.
  std::uint64_t left_steps_at_reset = 0;
  std::uint64_t right_steps_at_reset = 0;
  bool recognition_expected = true;  // the configuration asks for recognition
  bool recognition_running = true;   // a model was loaded
  bool tracking_stalled = false;     // no new pair within the stall timeout
  bool camera_degraded = false;      // frames dropped or left unpaired recently
  bool output_failed = false;        // an output could not open or lost its port
  bool heartbeat_lost = false;
  bool stopping = false;
};

drivers::ApplianceState appliance_state_from(const PipelineSnapshot& snapshot,
                                             const OutputsCondition& condition);

}  // namespace handgrid::daemon
