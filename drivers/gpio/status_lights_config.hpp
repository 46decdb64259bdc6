// How a board's status lights are wired, and how fast they blink.
#pragma once

#include "drivers/gpio/gpio_lines.hpp"
#include "drivers/gpio/light_pattern.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace handgrid::drivers {

// One line per lamp colour. A stack light uses green, amber and red; an RGB light uses red,
// green and blue (its channels); the unused one is ignored.
struct StatusLightsConfig {
  LightKind kind = LightKind::stack;
  LineSpec green;
  LineSpec amber;
  LineSpec red;
  LineSpec blue;
  BlinkPeriods blink;
  std::int64_t tick_ms = 20;  // how often the lines follow the published state
};

struct UsedLamp {
  std::string colour;  // "green", "amber", "red", "blue": for messages
  const LineSpec* line;
  bool LampLevels::*level;  // the lamp's field in LampLevels
};

// The lamps `config.kind` uses, in the order their lines are requested.
std::vector<UsedLamp> used_lamps(const StatusLightsConfig& config);

// Every problem with the configuration, empty when it is usable; checked before any line is
// requested so the integrator sees them all at once.
std::vector<std::string> config_problems(const StatusLightsConfig& config);

}  // namespace handgrid::drivers
