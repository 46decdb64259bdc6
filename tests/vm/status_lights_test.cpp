// The status lights on real kernel GPIO lines: StatusLights with the libgpiod back end drives the
// VM's gpio-sim chip "handgrid-sim" (green, amber, red on light-running, light-degraded,
// light-fault, offsets 0-2), and the pins are read back from gpio-sim's sysfs, as a lamp would
// see them. Timing tolerances are loose: the VM may run on TCG on a loaded machine.
#include "drivers/gpio/status_lights.hpp"
#include "drivers/gpio/gpiod_lines.hpp"
#include "tests/vm/gpio_sim_pin.hpp"
#include "tests/vm/sim_pin_recording.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <thread>

#include <gtest/gtest.h>

namespace handgrid::vm {
namespace {

using drivers::ApplianceState;
using drivers::GpioError;
using drivers::Health;
using drivers::StatusLights;
using drivers::StatusLightsConfig;
using namespace std::chrono_literals;

// Half periods of 300 ms and 80 ms, far enough apart to tell by measurement.
constexpr drivers::BlinkPeriods kBlink{.slow_ms = 600, .fast_ms = 160};

StatusLightsConfig sim_stack(bool active_low = false) {
  StatusLightsConfig config;
  config.kind = drivers::LightKind::stack;
  config.green = {.chip = "handgrid-sim", .offset = 0, .active_low = active_low};
  config.amber = {.chip = "handgrid-sim", .offset = 1, .active_low = active_low};
  config.red = {.chip = "handgrid-sim", .offset = 2, .active_low = active_low};
  config.blink = kBlink;
  config.tick_ms = 10;
  return config;
}

ApplianceState with_health(Health health, std::uint16_t fault_bits = 0, bool left = false,
                           bool right = false) {
  ApplianceState state;
  state.health = health;
  state.fault_bits = fault_bits;
  state.left.valid = left;
  state.right.valid = right;
  return state;
}

const ApplianceState kBothHands = with_health(Health::running, 0, true, true);

class StatusLightsVm : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string chip = handgrid_sim_chip_name();
    ASSERT_FALSE(chip.empty())
        << "no gpio-sim chip handgrid-sim: did tests/vm/guest/devices.sh run?";
    for (unsigned offset = 0; offset < 3; ++offset) pins_.emplace_back(chip, offset);
    for (const auto& pin : pins_) ASSERT_TRUE(pin.set_pull("pull-down"));
    lines_ = drivers::make_gpiod_lines();
  }

  // Green, amber, red as the pins show them.
  std::vector<int> levels() const { return {pins_[0].value(), pins_[1].value(), pins_[2].value()}; }

  // Polls the pins every 2 ms for up to 5 s.
  ::testing::AssertionResult eventually(const std::vector<int>& wanted) const {
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (levels() != wanted && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(2ms);
    }
    const auto got = levels();
    if (got == wanted) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "pins green/amber/red are " << got[0] << got[1] << got[2] << ", wanted " << wanted[0]
           << wanted[1] << wanted[2] << " within 5 s";
  }

  // Every pin keeps the level in `wanted` for `duration`.
  void expect_steady(const std::vector<int>& wanted, std::chrono::milliseconds duration) const {
    const auto recordings = record_pins(pins_, duration);
    for (std::size_t i = 0; i < recordings.size(); ++i) {
      EXPECT_EQ(recordings[i].first_value, wanted[i]) << "pin " << i;
      EXPECT_TRUE(recordings[i].edges.empty())
          << "pin " << i << " changed " << recordings[i].edges.size() << " times";
    }
  }

  // The lamp at `index` blinks with half periods near `half_ms` while the other two stay dark.
  void expect_blinking(std::size_t index, double half_ms,
                       std::chrono::milliseconds duration) const {
    const auto recordings = record_pins(pins_, duration);
    const auto halves = half_periods_ms(recordings[index]);
    const double expected_edges = static_cast<double>(duration.count()) / half_ms;
    EXPECT_GE(static_cast<double>(recordings[index].edges.size()), 0.6 * expected_edges)
        << "pin " << index << " changed " << recordings[index].edges.size() << " times";
    EXPECT_NEAR(median(halves), half_ms, 0.4 * half_ms) << "pin " << index;
    std::cout << "pin " << index << ": " << recordings[index].edges.size() << " edges in "
              << duration.count() << " ms, median half period " << median(halves) << " ms (nominal "
              << half_ms << ")\n";
    for (std::size_t i = 0; i < recordings.size(); ++i) {
      if (i == index) continue;
      EXPECT_EQ(recordings[i].first_value, 0) << "pin " << i;
      EXPECT_TRUE(recordings[i].edges.empty()) << "pin " << i;
    }
  }

  std::vector<GpioSimPin> pins_;
  std::unique_ptr<drivers::GpioLines> lines_;
};

// Before anything is published or the thread runs, every line is already driven dark, even
// where the pin idled lit (a pull-up, the level a released line may float to).
TEST_F(StatusLightsVm, LinesAreDrivenDarkAsTheyAreRequested) {
  for (const auto& pin : pins_) ASSERT_TRUE(pin.set_pull("pull-up"));
  ASSERT_TRUE(eventually({1, 1, 1}));
  const StatusLights lights(*lines_, sim_stack());
  EXPECT_EQ(levels(), (std::vector<int>{0, 0, 0}));
}

TEST_F(StatusLightsVm, BothHandsShowGreenSolid) {
  StatusLights lights(*lines_, sim_stack());
  lights.start();
  lights.publish(kBothHands);
  ASSERT_TRUE(eventually({1, 0, 0}));
  expect_steady({1, 0, 0}, 600ms);
}

TEST_F(StatusLightsVm, BootingBlinksAmberAndOneHandGreenSlowly) {
  StatusLights lights(*lines_, sim_stack());
  lights.start();
  expect_blinking(1, kBlink.slow_ms / 2.0, 1800ms);
  lights.publish(with_health(Health::running, 0, true, false));
  ASSERT_TRUE(eventually({1, 0, 0}));
  expect_blinking(0, kBlink.slow_ms / 2.0, 1800ms);
}

TEST_F(StatusLightsVm, HeartbeatLostBlinksRedFastOutputFaultSlowly) {
  StatusLights lights(*lines_, sim_stack());
  lights.start();
  lights.publish(with_health(Health::fault, drivers::fault_heartbeat_lost));
  ASSERT_TRUE(eventually({0, 0, 1}));
  expect_blinking(2, kBlink.fast_ms / 2.0, 800ms);
  lights.publish(with_health(Health::fault, drivers::fault_output | drivers::fault_heartbeat_lost));
  std::this_thread::sleep_for(100ms);  // let the new pattern take over before measuring it
  expect_blinking(2, kBlink.slow_ms / 2.0, 1800ms);
}

TEST_F(StatusLightsVm, LinesFoundByNameAloneShowTheCameraFault) {
  StatusLightsConfig config = sim_stack();
  config.green = {.line_name = "light-running"};
  config.amber = {.line_name = "light-degraded"};
  config.red = {.line_name = "light-fault"};
  StatusLights lights(*lines_, config);
  lights.start();
  lights.publish(with_health(Health::fault, drivers::fault_camera_lost));
  ASSERT_TRUE(eventually({0, 0, 1}));
  expect_steady({0, 0, 1}, 600ms);
}

TEST_F(StatusLightsVm, ActiveLowLinesIdleHighAndLightLow) {
  StatusLights lights(*lines_, sim_stack(true));
  EXPECT_EQ(levels(), (std::vector<int>{1, 1, 1}));
  lights.start();
  lights.publish(kBothHands);
  ASSERT_TRUE(eventually({0, 1, 1}));
  lights.stop();
  EXPECT_EQ(levels(), (std::vector<int>{1, 1, 1}));
}

TEST_F(StatusLightsVm, StopDarkensEveryLampAndKeepsItDarkUntilRelease) {
  auto lights = std::make_unique<StatusLights>(*lines_, sim_stack());
  lights->start();
  lights->publish(with_health(Health::degraded, drivers::fault_camera_lost, true, true));
  ASSERT_TRUE(eventually({0, 1, 0}));
  lights->stop();
  EXPECT_EQ(levels(), (std::vector<int>{0, 0, 0}));
  expect_steady({0, 0, 0}, 300ms);
  lights.reset();
  // Released, the lines can be had again.
  EXPECT_NO_THROW(StatusLights(*lines_, sim_stack()));
}

// A crash leaves the lines to the kernel, which releases them with the process; gpio-sim then
// lets them follow their pull, as a real pin may float to its pull resistor. The restart puts
// them dark at once.
TEST_F(StatusLightsVm, CrashReleasesTheLinesAndTheRestartDarkensThem) {
  ASSERT_TRUE(pins_[1].set_pull("pull-up"));
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      auto lines = drivers::make_gpiod_lines();
      StatusLights lights(*lines, sim_stack());
      lights.start();
      lights.publish(kBothHands);
      for (;;) pause();
    } catch (...) {
      _exit(3);
    }
  }
  struct Reaper {
    pid_t pid;
    ~Reaper() {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  };
  {
    const Reaper reaper{child};
    ASSERT_TRUE(eventually({1, 0, 0})) << "the child never lit green";
  }
  ASSERT_TRUE(eventually({0, 1, 0})) << "the killed child's lines were not released";
  const StatusLights restarted(*lines_, sim_stack());
  EXPECT_EQ(levels(), (std::vector<int>{0, 0, 0}));
}

// gpioinfo and the refusal of a second request both name handgridd as the lines' user; a chip
// that is not there is named, with where to look.
TEST_F(StatusLightsVm, RefusalsNameTheLinesUserOrTheMissingChip) {
  const StatusLights first(*lines_, sim_stack());
  FILE* gpioinfo = popen("gpioinfo handgrid-sim 2>&1", "r");
  ASSERT_NE(gpioinfo, nullptr);
  std::string output;
  char buffer[256];
  while (fgets(buffer, sizeof buffer, gpioinfo)) output += buffer;
  ASSERT_EQ(pclose(gpioinfo), 0) << output;
  for (const char* name : {"light-running", "light-degraded", "light-fault"}) {
    const auto at = output.find(name);
    ASSERT_NE(at, std::string::npos) << output;
    const std::string line = output.substr(at, output.find('\n', at) - at);
    EXPECT_NE(line.find("handgridd"), std::string::npos) << line;
  }
  try {
    const StatusLights second(*lines_, sim_stack());
    FAIL() << "the same lines were requested twice";
  } catch (const GpioError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("status light green"), std::string::npos) << text;
    EXPECT_NE(text.find("in use by 'handgridd'"), std::string::npos) << text;
  }
  StatusLightsConfig config = sim_stack();
  config.green.chip = "no-such-chip";
  try {
    const StatusLights lights(*lines_, config);
    FAIL() << "a missing chip went unnoticed";
  } catch (const GpioError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("'no-such-chip'"), std::string::npos) << text;
    EXPECT_NE(text.find("gpiodetect"), std::string::npos) << text;
  }
}

// A chip that is not there is named as the board file gives it, by number, label or path, with
// the same words from both libgpiod back ends: the libraries differ, the messages must not.
TEST_F(StatusLightsVm, MissingChipsAreNamedAsConfigured) {
  for (const std::string chip : {"99", "no-such-chip", "/dev/gpiochip99"}) {
    StatusLightsConfig config = sim_stack();
    config.amber.chip = chip;
    try {
      const StatusLights lights(*lines_, config);
      FAIL() << "the missing chip '" << chip << "' went unnoticed";
    } catch (const GpioError& e) {
      const std::string text = e.what();
      EXPECT_NE(text.find("status light amber"), std::string::npos) << text;
      EXPECT_NE(text.find("'" + chip + "' (" + std::strerror(ENOENT) + ")"), std::string::npos)
          << text;
    }
  }
}

}  // namespace
}  // namespace handgrid::vm
