// StatusLights on recording fake lines: the safe state before start and after stop, following
// the published state, failed and hung writes.
#include "drivers/gpio/status_lights.hpp"
#include "tests/drivers/gpio/fake_gpio_lines.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <future>
#include <thread>

namespace handgrid::drivers {
namespace {

StatusLightsConfig stack_config() {
  StatusLightsConfig config;
  config.kind = LightKind::stack;
  config.green = {.chip = "handgrid-sim", .offset = 0};
  config.amber = {.chip = "handgrid-sim", .offset = 1};
  config.red = {.chip = "handgrid-sim", .offset = 2, .active_low = true};
  return config;
}

ApplianceState running_with_both_hands() {
  ApplianceState state;
  state.health = Health::running;
  state.left.valid = true;
  state.right.valid = true;
  return state;
}

// Polls `condition` every 2 ms for up to 5 s: long enough for a loaded CI machine.
bool eventually(const std::function<bool()>& condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return condition();
}

TEST(StatusLights, RequestsEveryLampDarkInColourOrderBeforeStarting) {
  FakeGpioLines lines;
  const StatusLights lights(lines, stack_config());
  ASSERT_EQ(lines.lines().size(), 3u);
  for (unsigned i = 0; i < 3; ++i) {
    EXPECT_EQ(lines.lines()[i]->spec.offset, i);
    EXPECT_FALSE(lines.lines()[i]->requested_active) << "lamp " << i;
    EXPECT_EQ(lines.lines()[i]->writes, 0) << "lamp " << i;
  }
  EXPECT_TRUE(lines.lines()[2]->spec.active_low);
}

TEST(StatusLights, FollowsThePublishedState) {
  FakeGpioLines lines;
  StatusLights lights(lines, stack_config());
  lights.start();
  const auto& green = *lines.lines()[0];
  const auto& amber = *lines.lines()[1];
  const auto& red = *lines.lines()[2];
  // Booting until the first publish: amber starts its blink with the on half.
  EXPECT_TRUE(eventually([&] { return amber.active.load(); }));

  lights.publish(running_with_both_hands());
  EXPECT_TRUE(eventually([&] { return green.active && !amber.active && !red.active; }));

  ApplianceState fault;
  fault.health = Health::fault;
  fault.fault_bits = fault_camera_lost;
  lights.publish(fault);
  EXPECT_TRUE(eventually([&] { return !green.active && !amber.active && red.active; }));
}

TEST(StatusLights, StopDrivesEveryLampDarkAndKeepsTheLines) {
  FakeGpioLines lines;
  auto lights = std::make_unique<StatusLights>(lines, stack_config());
  lights->start();
  lights->publish(running_with_both_hands());
  ASSERT_TRUE(eventually([&] { return lines.lines()[0]->active.load(); }));

  lights->stop();
  for (const auto& line : lines.lines()) {
    EXPECT_FALSE(line->active);
    EXPECT_FALSE(line->released);
  }
  lights->stop();  // a second stop changes nothing
  lights.reset();
  for (const auto& line : lines.lines()) {
    EXPECT_FALSE(line->active);
    EXPECT_TRUE(line->released);
  }
}

TEST(StatusLights, RgbKindDrivesTheColourChannels) {
  FakeGpioLines lines;
  StatusLightsConfig config;
  config.kind = LightKind::rgb;
  config.red = {.offset = 5};
  config.green = {.offset = 6};
  config.blue = {.offset = 7};
  StatusLights lights(lines, config);
  ASSERT_EQ(lines.lines().size(), 3u);
  lights.start();
  ApplianceState degraded;
  degraded.health = Health::degraded;
  lights.publish(degraded);
  // Degraded is yellow on an RGB light: red and green channels, no blue.
  EXPECT_TRUE(eventually([&] {
    return lines.lines()[0]->active && lines.lines()[1]->active && !lines.lines()[2]->active;
  }));
}

TEST(StatusLights, AnUnusableConfigurationIsRefusedBeforeAnyRequest) {
  FakeGpioLines lines;
  StatusLightsConfig config = stack_config();
  config.amber = {.chip = "handgrid-sim"};
  try {
    StatusLights lights(lines, config);
    FAIL() << "accepted a lamp without a line";
  } catch (const GpioError& e) {
    EXPECT_NE(std::string(e.what()).find("amber"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(lines.lines().empty());
}

TEST(StatusLights, ARefusedLineNamesItsLamp) {
  FakeGpioLines lines;
  lines.refuse_offset = 2;
  try {
    StatusLights lights(lines, stack_config());
    FAIL() << "a refused line went unnoticed";
  } catch (const GpioError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("status light red"), std::string::npos) << text;
    EXPECT_NE(text.find("someone"), std::string::npos) << text;
  }
  // The lamps requested before the refusal are released again.
  for (const auto& line : lines.lines()) EXPECT_TRUE(line->released);
}

TEST(StatusLights, RefusedWritesAreCountedAndRetried) {
  FakeGpioLines lines;
  StatusLights lights(lines, stack_config());
  lines.writes_fail = true;
  lights.start();
  lights.publish(running_with_both_hands());
  ASSERT_TRUE(eventually([&] { return lights.write_failures() >= 2; }));
  EXPECT_FALSE(lines.lines()[0]->active);
  lines.writes_fail = false;
  EXPECT_TRUE(eventually([&] { return lines.lines()[0]->active.load(); }));
}

// The producer is the tracking loop: a GPIO write that hangs must not reach it.
TEST(StatusLights, PublishReturnsWhileAWriteHangs) {
  FakeGpioLines lines;
  StatusLights lights(lines, stack_config());
  lines.close_gate();
  lights.start();
  ASSERT_TRUE(lines.wait_for_blocked_write()) << "the lights never wrote";
  auto publishing = std::async(std::launch::async, [&] {
    for (int i = 0; i < 1000; ++i) lights.publish(running_with_both_hands());
  });
  EXPECT_EQ(publishing.wait_for(std::chrono::seconds(5)), std::future_status::ready);
  lines.open_gate();
  EXPECT_TRUE(eventually([&] { return lines.lines()[0]->active.load(); }));
}

}  // namespace
}  // namespace handgrid::drivers
