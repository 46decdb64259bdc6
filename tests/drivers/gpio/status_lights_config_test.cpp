// Which lines a light kind uses, and the configuration mistakes reported before any request.
#include "drivers/gpio/status_lights_config.hpp"

#include <gtest/gtest.h>

namespace handgrid::drivers {
namespace {

StatusLightsConfig wired(LightKind kind) {
  StatusLightsConfig config;
  config.kind = kind;
  config.green.offset = 0;
  config.amber.offset = 1;
  config.red.offset = 2;
  config.blue.line_name = "light-blue";
  return config;
}

TEST(StatusLightsConfig, StackUsesGreenAmberRed) {
  const auto config = wired(LightKind::stack);
  const auto lamps = used_lamps(config);
  ASSERT_EQ(lamps.size(), 3u);
  EXPECT_EQ(lamps[0].colour, "green");
  EXPECT_EQ(lamps[0].line, &config.green);
  EXPECT_EQ(lamps[1].colour, "amber");
  EXPECT_EQ(lamps[2].colour, "red");
  EXPECT_EQ(lamps[2].level, &LampLevels::red);
}

TEST(StatusLightsConfig, RgbUsesRedGreenBlue) {
  const auto config = wired(LightKind::rgb);
  const auto lamps = used_lamps(config);
  ASSERT_EQ(lamps.size(), 3u);
  EXPECT_EQ(lamps[0].colour, "red");
  EXPECT_EQ(lamps[1].colour, "green");
  EXPECT_EQ(lamps[2].colour, "blue");
  EXPECT_EQ(lamps[2].line, &config.blue);
}

TEST(StatusLightsConfig, DefaultsWithLinesAreUsable) {
  EXPECT_TRUE(config_problems(wired(LightKind::stack)).empty());
  EXPECT_TRUE(config_problems(wired(LightKind::rgb)).empty());
}

TEST(StatusLightsConfig, EveryProblemIsReported) {
  StatusLightsConfig config = wired(LightKind::stack);
  config.amber.offset.reset();
  config.blink.fast_ms = 30;  // under two 20 ms ticks
  config.blink.slow_ms = 30;  // not longer than the fast one
  const auto problems = config_problems(config);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[0].find("amber"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("fast blink"), std::string::npos) << problems[1];
  EXPECT_NE(problems[2].find("slow blink"), std::string::npos) << problems[2];
}

TEST(StatusLightsConfig, AnUnusedLampNeedsNoLine) {
  StatusLightsConfig config = wired(LightKind::stack);
  config.blue = {};
  EXPECT_TRUE(config_problems(config).empty());
  config = wired(LightKind::rgb);
  config.amber = {};
  EXPECT_TRUE(config_problems(config).empty());
}

TEST(StatusLightsConfig, DescribeNamesTheLineAsTheEngineerWroteIt) {
  EXPECT_EQ(describe({.chip = "pinctrl-bcm2711", .offset = 17}), "pinctrl-bcm2711 line 17");
  EXPECT_EQ(describe({.offset = 2, .active_low = true}), "gpiochip0 line 2 (active-low)");
  EXPECT_EQ(describe({.line_name = "light-fault"}), "line light-fault");
  EXPECT_EQ(describe({.chip = "handgrid-sim", .line_name = "light-fault"}),
            "handgrid-sim line light-fault");
}

}  // namespace
}  // namespace handgrid::drivers
