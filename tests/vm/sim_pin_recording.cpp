#include "tests/vm/sim_pin_recording.hpp"

#include <algorithm>
#include <fstream>
#include <thread>

namespace handgrid::vm {

std::string handgrid_sim_chip_name() {
  std::ifstream in("/sys/kernel/config/gpio-sim/handgrid/bank0/chip_name");
  std::string name;
  in >> name;
  return name;
}

std::vector<PinRecording> record_pins(const std::vector<GpioSimPin>& pins,
                                      std::chrono::milliseconds duration) {
  using Clock = std::chrono::steady_clock;
  std::vector<PinRecording> recordings(pins.size());
  std::vector<int> last(pins.size(), -2);
  const auto start = Clock::now();
  for (auto now = start; now - start < duration; now = Clock::now()) {
    const double t_ms = std::chrono::duration<double, std::milli>(now - start).count();
    for (std::size_t i = 0; i < pins.size(); ++i) {
      const int value = pins[i].value();
      if (value < 0) {
        ++recordings[i].unreadable_samples;
        continue;
      }
      if (last[i] == -2) {
        recordings[i].first_value = value;
      } else if (value != last[i]) {
        recordings[i].edges.push_back({t_ms, value});
      }
      last[i] = value;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return recordings;
}

std::vector<double> half_periods_ms(const PinRecording& recording) {
  std::vector<double> halves;
  for (std::size_t i = 1; i < recording.edges.size(); ++i) {
    halves.push_back(recording.edges[i].t_ms - recording.edges[i - 1].t_ms);
  }
  return halves;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace handgrid::vm
