#include "drivers/gpio/status_lights_config.hpp"

namespace handgrid::drivers {

std::vector<UsedLamp> used_lamps(const StatusLightsConfig& config) {
  if (config.kind == LightKind::rgb) {
    return {{"red", &config.red, &LampLevels::red},
            {"green", &config.green, &LampLevels::green},
            {"blue", &config.blue, &LampLevels::blue}};
  }
  return {{"green", &config.green, &LampLevels::green},
          {"amber", &config.amber, &LampLevels::amber},
          {"red", &config.red, &LampLevels::red}};
}

std::vector<std::string> config_problems(const StatusLightsConfig& config) {
  std::vector<std::string> problems;
  for (const auto& lamp : used_lamps(config)) {
    if (lamp.line->line_name.empty() && !lamp.line->offset) {
      problems.push_back("the " + lamp.colour + " light has neither a line offset nor a line name");
    }
  }
  if (config.tick_ms < 1 || config.tick_ms > 200) {
    problems.push_back("the lights' tick must be 1 to 200 ms, is " +
                       std::to_string(config.tick_ms));
  }
  // Each half of a blink must last at least one tick, or the lamp would skip whole phases.
  if (config.blink.fast_ms < 2 * config.tick_ms) {
    problems.push_back("the fast blink period (" + std::to_string(config.blink.fast_ms) +
                       " ms) must be at least two ticks (" + std::to_string(2 * config.tick_ms) +
                       " ms)");
  }
  if (config.blink.slow_ms <= config.blink.fast_ms) {
    problems.push_back("the slow blink period (" + std::to_string(config.blink.slow_ms) +
                       " ms) must be longer than the fast one (" +
                       std::to_string(config.blink.fast_ms) + " ms)");
  }
  return problems;
}

}  // namespace handgrid::drivers
