// Drives the status lights from the latest published appliance state, on its own thread at a
// fixed tick, so the tracking loop never waits for a GPIO write.
#pragma once

#include "drivers/gpio/gpio_lines.hpp"
#include "drivers/gpio/light_pattern.hpp"
#include "drivers/gpio/status_lights_config.hpp"
#include "drivers/outputs/appliance_state.hpp"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace handgrid::drivers {

class StatusLights {
 public:
  // Checks the configuration and requests every lamp's line already dark (the safe state), so a
  // restart after a crash puts the lamps to a defined level at once. Throws GpioError naming the
  // lamp and what to check.
  StatusLights(GpioLines& lines, const StatusLightsConfig& config);
  // stop(), then releases the lines.
  ~StatusLights();
  StatusLights(const StatusLights&) = delete;
  StatusLights& operator=(const StatusLights&) = delete;

  // Starts following the published state; until the first publish the lights show booting.
  void start();
  // Wait-free: only the state's pattern is stored, for the next tick to show.
  void publish(const ApplianceState& state) noexcept;
  // Ends the thread and drives every lamp dark; the lines stay requested (and dark) until the
  // object is destroyed. Safe to call more than once.
  void stop();

  // Writes the kernel refused since construction (each retried on the next tick).
  std::uint64_t write_failures() const { return write_failures_.load(); }

 private:
  struct Lamp {
    std::unique_ptr<OutputLine> line;
    bool LampLevels::*level;
    bool written = false;  // the level the line was last driven to
  };

  void run();
  void drive(const LampLevels& levels, bool force);

  StatusLightsConfig config_;
  std::vector<Lamp> lamps_;
  std::atomic<LightPattern> published_{LightPattern::booting};
  std::atomic<std::uint64_t> write_failures_{0};
  std::mutex stop_mutex_;
  std::condition_variable stop_signal_;
  bool stop_requested_ = false;
  std::thread thread_;
};

}  // namespace handgrid::drivers
