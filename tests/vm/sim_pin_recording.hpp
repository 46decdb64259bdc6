// Records what gpio-sim's pins do over time, as a lamp would see them: the level changes of
// several pins sampled together, and the durations between them.
#pragma once

#include "tests/vm/gpio_sim_pin.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace handgrid::vm {

// The gpiochipN name of the VM's simulated chip labelled handgrid-sim (tests/vm/guest/devices.sh),
// from gpio-sim's configfs; empty when it is not there.
std::string handgrid_sim_chip_name();

struct PinEdge {
  double t_ms;  // since the recording began
  int value;    // the level from here on
};

struct PinRecording {
  int first_value = -1;
  std::vector<PinEdge> edges;
  int unreadable_samples = 0;
};

// Samples every pin about once a millisecond for `duration`.
std::vector<PinRecording> record_pins(const std::vector<GpioSimPin>& pins,
                                      std::chrono::milliseconds duration);

// Durations between consecutive edges, ms: the blink's half periods (the stretch before the
// first edge is cut off by the recording's start and left out).
std::vector<double> half_periods_ms(const PinRecording& recording);

double median(std::vector<double> values);

}  // namespace handgrid::vm
