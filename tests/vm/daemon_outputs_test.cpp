// handgridd itself driving the robot-controller outputs on real kernel devices: the daemon runs
// its embedded replay with CAN on vcan0 and the stack light on the gpio-sim chip, and the test
// is the controller and the lamp: it reads the frames off the bus and the pins from gpio-sim,
// sends the controller's commands, and stops the daemon as systemd would.
#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "tests/vm/gpio_sim_pin.hpp"
#include "tests/vm/sim_pin_recording.hpp"
#include "tests/vm/unique_fd.hpp"

namespace handgrid::vm {
namespace {

using namespace std::chrono_literals;

// Identifiers and layouts of config/handgrid.dbc at the default base 0x100.
constexpr canid_t kStatusId = 0x100;
constexpr canid_t kLeftPositionId = 0x101;
constexpr canid_t kRightPositionId = 0x102;
constexpr canid_t kCmdTrackingId = 0x110;
constexpr std::uint8_t kHealthRunning = 1;
constexpr std::uint8_t kHealthFault = 3;

struct StatusFrame {
  std::uint8_t health;
  bool tracking_enabled;
  bool fault_tracking_disabled;
  std::uint16_t frame_counter;
};

StatusFrame decode_status(const can_frame& f) {
  return {.health = f.data[0],
          .tracking_enabled = (f.data[1] & 0x01) != 0,
          .fault_tracking_disabled = (f.data[2] & 0x40) != 0,
          .frame_counter = static_cast<std::uint16_t>(f.data[4] | (f.data[5] << 8))};
}

struct PositionFrame {
  int x_mm, y_mm, z_mm;
  bool valid;
};

PositionFrame decode_position(const can_frame& f) {
  auto s16 = [&](int at) {
    return static_cast<int>(static_cast<std::int16_t>(f.data[at] | (f.data[at + 1] << 8)));
  };
  return {s16(0), s16(2), s16(4), (f.data[6] & 0x01) != 0};
}

UniqueFd open_bus(const char* interface) {
  UniqueFd s(::socket(PF_CAN, SOCK_RAW, CAN_RAW));
  if (!s.valid()) return s;
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(::if_nametoindex(interface));
  if (addr.can_ifindex == 0 ||
      ::bind(s.get(), reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    return UniqueFd();
  }
  return s;
}

// The daemon as a child process with its output in a file, stopped with SIGTERM (then SIGKILL)
// when the test ends early.
class Daemon {
 public:
  Daemon(const std::filesystem::path& config, const std::filesystem::path& log) {
    pid_ = ::fork();
    if (pid_ == 0) {
      const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(out, STDOUT_FILENO);
      ::dup2(out, STDERR_FILENO);
      ::execl(HANDGRID_DAEMON, HANDGRID_DAEMON, "--config", config.c_str(), nullptr);
      ::_exit(127);
    }
  }
  ~Daemon() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;

  bool started() const { return pid_ > 0; }
  // SIGTERM, then the exit status within `within`; -1 when it is still running.
  int terminate(std::chrono::milliseconds within) {
    ::kill(pid_, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + within;
    int status = 0;
    while (std::chrono::steady_clock::now() < deadline) {
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(5ms);
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
};

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class DaemonOutputsVm : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string chip = handgrid_sim_chip_name();
    ASSERT_FALSE(chip.empty())
        << "no gpio-sim chip handgrid-sim: did tests/vm/guest/devices.sh run?";
    for (unsigned offset = 0; offset < 3; ++offset) pins_.emplace_back(chip, offset);
    for (const auto& pin : pins_) ASSERT_TRUE(pin.set_pull("pull-down"));
    bus_ = open_bus("vcan0");
    ASSERT_TRUE(bus_.valid()) << "cannot listen on vcan0: " << std::strerror(errno);

    char dir_template[] = "/tmp/handgridd-outputs-XXXXXX";
    ASSERT_NE(::mkdtemp(dir_template), nullptr);
    dir_ = dir_template;
    // The embedded default (the looping replay) with both outputs on; lights on the chip and line
    // names the test VM and the dev-host board file share. No Modbus: nothing here reads it. The
    // replay goes as fast as the tracker takes it: the VM's emulated CPU tracks a few pairs a
    // second, and at the recorded 60 fps the dropped frames would rightly show as degraded.
    std::ofstream(dir_ / "handgrid.yaml") << "cameras:\n"
                                             "  replay:\n"
                                             "    speed: max\n"
                                             "outputs:\n"
                                             "  modbus:\n"
                                             "    tcp:\n"
                                             "      enabled: false\n"
                                             "  can:\n"
                                             "    enabled: true\n"
                                             "    interface: vcan0\n"
                                             "  lights:\n"
                                             "    enabled: true\n"
                                             "    kind: stack\n"
                                             "    chip: handgrid-sim\n"
                                             "log:\n"
                                             "  hand_positions_hz: 1\n";
  }

  void TearDown() override {
    if (HasFailure()) std::cerr << "handgridd said:\n" << read_file(log_path());
    std::filesystem::remove_all(dir_);
  }

  std::filesystem::path config_path() const { return dir_ / "handgrid.yaml"; }
  std::filesystem::path log_path() const { return dir_ / "handgridd.log"; }

  // Green, amber, red as the lamp sees them.
  std::vector<int> lamps() const { return {pins_[0].value(), pins_[1].value(), pins_[2].value()}; }

  // Reads frames until `accept` takes one; false at the deadline.
  template <typename Accept>
  bool receive_until(Accept accept, std::chrono::seconds within) {
    const auto deadline = std::chrono::steady_clock::now() + within;
    while (std::chrono::steady_clock::now() < deadline) {
      if (!wait_readable(bus_.get(), 100)) continue;
      can_frame frame{};
      if (::read(bus_.get(), &frame, sizeof frame) != sizeof frame) continue;
      if (accept(frame)) return true;
    }
    return false;
  }

  // The first status frame from `from` on whose health is `health`.
  bool status_becomes(std::uint8_t health, std::chrono::seconds within, StatusFrame& seen) {
    return receive_until(
        [&](const can_frame& f) {
          if (f.can_id != kStatusId) return false;
          seen = decode_status(f);
          return seen.health == health;
        },
        within);
  }

  void send_tracking(bool enable) {
    can_frame command{};
    command.can_id = kCmdTrackingId;
    command.len = 1;
    command.data[0] = enable ? 1 : 0;
    ASSERT_EQ(::write(bus_.get(), &command, sizeof command), static_cast<ssize_t>(sizeof command))
        << std::strerror(errno);
  }

  std::vector<GpioSimPin> pins_;
  UniqueFd bus_;
  std::filesystem::path dir_;
};

// Booting to running: status frames report running and count frames, both hands' position
// frames carry positions inside the simulated workbench's volume, and the stack light shows
// green without amber or red (green solid or slow blink, depending on the hands in view).
TEST_F(DaemonOutputsVm, RunningDaemonPublishesHandsOnCanAndLightsGreen) {
  Daemon daemon(config_path(), log_path());
  ASSERT_TRUE(daemon.started());

  StatusFrame status{};
  ASSERT_TRUE(status_becomes(kHealthRunning, 40s, status))
      << "no HG_Status frame with health running within 40 s; last health " << int(status.health);
  EXPECT_TRUE(status.tracking_enabled);
  // Status frames come at 10 Hz, pairs at the emulated CPU's pace: the counter moves within
  // a few status frames.
  StatusFrame later{};
  EXPECT_TRUE(receive_until(
      [&](const can_frame& f) {
        if (f.can_id != kStatusId) return false;
        later = decode_status(f);
        return later.frame_counter != status.frame_counter;
      },
      10s))
      << "the frame counter stays at " << status.frame_counter;
  EXPECT_EQ(later.health, kHealthRunning);

  int valid_left = 0;
  int valid_right = 0;
  ASSERT_TRUE(receive_until(
      [&](const can_frame& f) {
        if (f.can_id != kLeftPositionId && f.can_id != kRightPositionId) return false;
        const PositionFrame p = decode_position(f);
        if (!p.valid) return false;
        // The volume of interest of config/handgrid.yaml's grid (x 300..1400, y -100..400,
        // z 0..300 mm), with a hand's half size around it.
        EXPECT_GE(p.x_mm, 250);
        EXPECT_LE(p.x_mm, 1450);
        EXPECT_GE(p.y_mm, -150);
        EXPECT_LE(p.y_mm, 450);
        EXPECT_GE(p.z_mm, -50);
        EXPECT_LE(p.z_mm, 350);
        (f.can_id == kLeftPositionId ? valid_left : valid_right) += 1;
        return valid_left >= 3 && valid_right >= 3;
      },
      20s))
      << "valid position frames: left " << valid_left << ", right " << valid_right;

  // The lamps over two slow-blink periods in which every status frame said running (on the
  // VM's emulated CPU a pair can take longer than the stall timeout, and the appliance then
  // rightly shows a fault for a moment: such windows are sampled again).
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  bool window_all_running = false;
  std::vector<PinRecording> seen;
  while (!window_all_running && std::chrono::steady_clock::now() < deadline) {
    std::thread lamp([&] { seen = record_pins(pins_, 2000ms); });
    int running = 0;
    int other = 0;
    receive_until(
        [&](const can_frame& f) {
          if (f.can_id == kStatusId)
            (decode_status(f).health == kHealthRunning ? running : other)++;
          return false;
        },
        2s);
    lamp.join();
    window_all_running = other == 0 && running >= 10;
  }
  ASSERT_TRUE(window_all_running) << "no 2 s stretch of running within 30 s";
  const auto lit_at_some_time = [](const PinRecording& r) {
    return r.first_value == 1 || !r.edges.empty();
  };
  EXPECT_TRUE(lit_at_some_time(seen[0])) << "green never lit while running";
  EXPECT_TRUE(seen[1].first_value == 0 && seen[1].edges.empty()) << "amber lit while running";
  EXPECT_TRUE(seen[2].first_value == 0 && seen[2].edges.empty()) << "red lit while running";
}

// The controller turns tracking off over CAN: the status says so and the light turns red; on
// again, and the appliance is back to running and green.
TEST_F(DaemonOutputsVm, ControllerCommandOverCanTurnsTrackingOffAndOn) {
  Daemon daemon(config_path(), log_path());
  ASSERT_TRUE(daemon.started());
  StatusFrame status{};
  ASSERT_TRUE(status_becomes(kHealthRunning, 40s, status));

  send_tracking(false);
  ASSERT_TRUE(receive_until(
      [&](const can_frame& f) {
        if (f.can_id != kStatusId) return false;
        status = decode_status(f);
        return !status.tracking_enabled;
      },
      10s))
      << "the status never showed tracking disabled";
  EXPECT_TRUE(status.fault_tracking_disabled);
  EXPECT_EQ(status.health, kHealthFault);
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (lamps() != std::vector<int>{0, 0, 1} && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_EQ(lamps(), (std::vector<int>{0, 0, 1})) << "not red solid with tracking off";

  send_tracking(true);
  ASSERT_TRUE(status_becomes(kHealthRunning, 10s, status))
      << "not running again after tracking was enabled";
  EXPECT_TRUE(status.tracking_enabled);
  EXPECT_FALSE(status.fault_tracking_disabled);
}

// SIGTERM, as systemd stops the service: a clean exit within a second (three on the VM's
// emulated CPU), the lamps dark, and the bus quiet afterwards.
TEST_F(DaemonOutputsVm, SigtermLeavesLightsDarkAndTheBusQuiet) {
  Daemon daemon(config_path(), log_path());
  ASSERT_TRUE(daemon.started());
  StatusFrame status{};
  ASSERT_TRUE(status_becomes(kHealthRunning, 40s, status));

  EXPECT_EQ(daemon.terminate(3000ms), 0) << "no clean exit within 3 s of SIGTERM";
  EXPECT_EQ(lamps(), (std::vector<int>{0, 0, 0})) << "lamps not dark after the stop";
  // Whatever was queued before the exit has arrived by now; nothing may follow.
  std::this_thread::sleep_for(200ms);
  while (wait_readable(bus_.get(), 0)) {
    can_frame stale{};
    ASSERT_GT(::read(bus_.get(), &stale, sizeof stale), 0);
  }
  EXPECT_FALSE(wait_readable(bus_.get(), 500)) << "frames on the bus after the daemon stopped";
  EXPECT_NE(read_file(log_path()).find("handgridd: stopped on signal"), std::string::npos);
}

}  // namespace
}  // namespace handgrid::vm
