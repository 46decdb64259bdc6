// GPIO lines through libgpiod (v1, as Debian 12 ships) on the VM's gpio-sim chip "handgrid-sim",
// checked from the simulated pin's side: the interface the status-light driver will use.
#include <gpiod.h>

#include <cerrno>
#include <cstring>
#include <memory>

#include <gtest/gtest.h>

#include "tests/vm/gpio_sim_pin.hpp"

namespace handgrid::vm {
namespace {

constexpr const char* kConsumer = "handgrid-vm-test";

struct ChipCloser {
  void operator()(gpiod_chip* chip) const { gpiod_chip_close(chip); }
};
using Chip = std::unique_ptr<gpiod_chip, ChipCloser>;

Chip open_sim_chip() { return Chip(gpiod_chip_open_by_label("handgrid-sim")); }

TEST(GpioLine, ChipCarriesTheBoardFilesLightNames) {
  Chip chip = open_sim_chip();
  ASSERT_NE(chip, nullptr) << "no chip labelled handgrid-sim: " << std::strerror(errno);
  EXPECT_EQ(gpiod_chip_num_lines(chip.get()), 8u);
  const char* names[] = {"light-running", "light-degraded", "light-fault", "button"};
  for (unsigned offset = 0; offset < 4; ++offset) {
    gpiod_line* line = gpiod_chip_find_line(chip.get(), names[offset]);
    ASSERT_NE(line, nullptr) << names[offset];
    EXPECT_EQ(gpiod_line_offset(line), offset) << names[offset];
  }
}

TEST(GpioLine, OutputSetThroughLibgpiodReachesTheSimulatedPin) {
  Chip chip = open_sim_chip();
  ASSERT_NE(chip, nullptr) << std::strerror(errno);
  gpiod_line* line = gpiod_chip_find_line(chip.get(), "light-fault");
  ASSERT_NE(line, nullptr);
  ASSERT_EQ(gpiod_line_request_output(line, kConsumer, 0), 0) << std::strerror(errno);
  const GpioSimPin pin(gpiod_chip_name(chip.get()), gpiod_line_offset(line));

  EXPECT_EQ(pin.value(), 0);
  ASSERT_EQ(gpiod_line_set_value(line, 1), 0);
  EXPECT_EQ(pin.value(), 1);
  ASSERT_EQ(gpiod_line_set_value(line, 0), 0);
  EXPECT_EQ(pin.value(), 0);
  gpiod_line_release(line);
}

TEST(GpioLine, InputReadThroughLibgpiodFollowsTheSimulatedPull) {
  Chip chip = open_sim_chip();
  ASSERT_NE(chip, nullptr) << std::strerror(errno);
  gpiod_line* line = gpiod_chip_find_line(chip.get(), "button");
  ASSERT_NE(line, nullptr);
  const GpioSimPin pin(gpiod_chip_name(chip.get()), gpiod_line_offset(line));
  ASSERT_TRUE(pin.set_pull("pull-down"));
  ASSERT_EQ(gpiod_line_request_input(line, kConsumer), 0) << std::strerror(errno);

  EXPECT_EQ(gpiod_line_get_value(line), 0);
  ASSERT_TRUE(pin.set_pull("pull-up"));
  EXPECT_EQ(gpiod_line_get_value(line), 1);
  ASSERT_TRUE(pin.set_pull("pull-down"));
  EXPECT_EQ(gpiod_line_get_value(line), 0);
  gpiod_line_release(line);
}

// Edge events come through the interrupt simulator, the module built with a patched call.
TEST(GpioLine, RisingEdgeOnTheSimulatedPinArrivesAsAnEvent) {
  Chip chip = open_sim_chip();
  ASSERT_NE(chip, nullptr) << std::strerror(errno);
  gpiod_line* line = gpiod_chip_find_line(chip.get(), "button");
  ASSERT_NE(line, nullptr);
  const GpioSimPin pin(gpiod_chip_name(chip.get()), gpiod_line_offset(line));
  ASSERT_TRUE(pin.set_pull("pull-down"));
  ASSERT_EQ(gpiod_line_request_rising_edge_events(line, kConsumer), 0) << std::strerror(errno);

  ASSERT_TRUE(pin.set_pull("pull-up"));
  const timespec two_seconds{2, 0};
  ASSERT_EQ(gpiod_line_event_wait(line, &two_seconds), 1) << "no edge event within 2 s";
  gpiod_line_event event{};
  ASSERT_EQ(gpiod_line_event_read(line, &event), 0);
  EXPECT_EQ(event.event_type, GPIOD_LINE_EVENT_RISING_EDGE);
  gpiod_line_release(line);
}

}  // namespace
}  // namespace handgrid::vm
