// The CAN output on the VM's vcan buses: the frames a listener on the bus receives, commands a
// controller sends, a transmit queue the kernel keeps full, error frames and bus-off, and the
// interface going down, vanishing and coming back.
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "drivers/can/can_output_config.hpp"
#include "drivers/can/socketcan_bus.hpp"
#include "tests/vm/unique_fd.hpp"
#include "tests/vm/vcan_link.hpp"

namespace handgrid::vm {
namespace {

using drivers::CanLinkState;
using drivers::CanOutput;
using drivers::CanOutputConfig;
using drivers::ControllerCommand;
using namespace std::chrono_literals;

// Generous: the VM may run on an emulated CPU beside other work.
constexpr auto kDeadline = 10s;

UniqueFd open_listener(const std::string& interface, bool fd_frames = false) {
  UniqueFd s(::socket(PF_CAN, SOCK_RAW, CAN_RAW));
  if (!s.valid()) return s;
  if (fd_frames) {
    const int on = 1;
    ::setsockopt(s.get(), SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on);
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(::if_nametoindex(interface.c_str()));
  if (addr.can_ifindex == 0 ||
      ::bind(s.get(), reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    return UniqueFd();
  }
  return s;
}

// Reads frames until one with `id` arrives; false after the deadline.
bool receive_id(const UniqueFd& s, canid_t id, canfd_frame& out,
                std::chrono::steady_clock::duration within = kDeadline) {
  const auto deadline = std::chrono::steady_clock::now() + within;
  while (std::chrono::steady_clock::now() < deadline) {
    if (!wait_readable(s.get(), 100)) continue;
    canfd_frame f{};
    if (::read(s.get(), &f, sizeof f) <= 0) return false;
    if (f.can_id == id) {
      out = f;
      return true;
    }
  }
  return false;
}

bool write_frame(const UniqueFd& s, canid_t id, std::vector<std::uint8_t> data) {
  can_frame f{};
  f.can_id = id;
  f.can_dlc = static_cast<std::uint8_t>(data.size());
  std::copy(data.begin(), data.end(), f.data);
  return ::write(s.get(), &f, sizeof f) == static_cast<ssize_t>(sizeof f);
}

bool eventually(const std::function<bool()>& condition) {
  const auto deadline = std::chrono::steady_clock::now() + kDeadline;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(10ms);
  }
  return condition();
}

int sh(const std::string& command) { return std::system(command.c_str()); }

class RecordingSink final : public drivers::ControllerCommandSink {
 public:
  void submit(const ControllerCommand& command) override {
    const std::lock_guard lock(mutex_);
    commands_.push_back(command);
  }
  std::vector<ControllerCommand> commands() const {
    const std::lock_guard lock(mutex_);
    return commands_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<ControllerCommand> commands_;
};

drivers::ApplianceState known_state(std::uint32_t frame_counter) {
  drivers::ApplianceState s;
  s.health = drivers::Health::running;
  s.frame_counter = frame_counter;
  s.frame_rate_hz = 30;
  s.left.valid = true;
  s.left.position_m = {0.1234, -0.0456, 1.5};
  s.right.action_decided = true;
  s.right.action = Action::grasp_bolt;
  s.right.action_confidence = 0.876;
  s.right.last_step = Action::reach_bolt;
  s.right.steps_completed = 0x01020304;
  return s;
}

std::unique_ptr<CanOutput> output_on(const std::string& interface, RecordingSink& sink,
                                     bool fd = false) {
  CanOutputConfig config;
  config.enabled = true;
  config.interface = interface;
  config.fd = fd;
  return drivers::make_can_output(config, sink);
}

std::vector<std::uint8_t> payload(const canfd_frame& f) { return {f.data, f.data + f.len}; }

TEST(CanOutputOnVcan, SendsTheStateAsDbcFramesAndDeliversTheControllersCommands) {
  UniqueFd listener = open_listener("vcan0");
  ASSERT_TRUE(listener.valid()) << "vcan0: " << std::strerror(errno);
  RecordingSink sink;
  auto output = output_on("vcan0", sink);
  output->start();
  output->publish(known_state(0x12345));

  canfd_frame f{};
  // Hand-computed from the DBC: 123 mm, -46 mm, 1500 mm little-endian, valid, counter 0x45.
  ASSERT_TRUE(receive_id(listener, 0x101, f)) << "no HG_LeftPosition";
  EXPECT_EQ(payload(f),
            (std::vector<std::uint8_t>{0x7B, 0x00, 0xD2, 0xFF, 0xDC, 0x05, 0x01, 0x45}));
  // grasp_bolt, decided, 88 %, reach_bolt, 0x01020304.
  ASSERT_TRUE(receive_id(listener, 0x106, f)) << "no HG_RightAction";
  EXPECT_EQ(payload(f),
            (std::vector<std::uint8_t>{0x05, 0x01, 0x58, 0x04, 0x04, 0x03, 0x02, 0x01}));
  ASSERT_TRUE(receive_id(listener, 0x100, f)) << "no HG_Status";
  ASSERT_EQ(f.len, 8);
  EXPECT_EQ(f.data[0], 1);     // running
  EXPECT_EQ(f.data[4], 0x45);  // frame counter 0x2345, little-endian
  EXPECT_EQ(f.data[5], 0x23);
  EXPECT_EQ(f.data[6], 60);  // 30 Hz in 0.5 Hz steps
  const int alive = f.data[1] >> 4;
  ASSERT_TRUE(receive_id(listener, 0x100, f)) << "only one HG_Status";
  EXPECT_EQ(f.data[1] >> 4, (alive + 1) & 0x0F);
  EXPECT_FALSE(output->status().fault()) << output->status().last_error;

  // The listener plays the controller.
  ASSERT_TRUE(write_frame(listener, 0x120, {0x01}));  // not ours: filtered out
  ASSERT_TRUE(write_frame(listener, 0x110, {0x00}));
  ASSERT_TRUE(write_frame(listener, 0x112, {0x03}));
  ASSERT_TRUE(write_frame(listener, 0x113, {0x07, 0x01}));
  ASSERT_TRUE(eventually([&] { return sink.commands().size() >= 3; }));
  const auto commands = sink.commands();
  ASSERT_EQ(commands.size(), 3u);
  EXPECT_EQ(commands[0].kind, ControllerCommand::Kind::set_tracking);
  EXPECT_EQ(commands[0].value, 0u);
  EXPECT_EQ(commands[1].kind, ControllerCommand::Kind::select_task_model);
  EXPECT_EQ(commands[1].value, 3u);
  EXPECT_EQ(commands[2].kind, ControllerCommand::Kind::heartbeat);
  EXPECT_EQ(commands[2].value, 0x0107u);
}

// vcan transmits at once and never fills, so a token-bucket qdisc that lets about sixty frames
// a second through and queues two stands in for a slow, busy bus.
class SlowVcan1 : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(sh("tc qdisc add dev vcan1 root tbf rate 8kbit burst 32 limit 32"), 0)
        << "cannot slow vcan1 down with a tbf qdisc";
  }
  void TearDown() override { sh("tc qdisc del dev vcan1 root"); }
};

TEST_F(SlowVcan1, AFullQueueDropsTheOldestMotionFramesAndStatusStillGetsThrough) {
  {
    drivers::SocketCanBus bus("vcan1", 0x100, false);
    ASSERT_TRUE(bus.reopen()) << bus.last_error();
    drivers::CanFrame frame;
    frame.id = 0x101;
    frame.size = 8;
    int full = 0;
    for (int i = 0; i < 50; ++i) {
      if (bus.send(frame) == drivers::CanSendResult::queue_full) ++full;
    }
    EXPECT_GT(full, 0) << "the kernel took 50 frames into a queue of two";
    EXPECT_EQ(bus.link_state(), CanLinkState::error_active);
  }

  RecordingSink sink;
  auto output = output_on("vcan1", sink);
  output->start();
  // Four motion frames per published frame pair, about 400 a second, against sixty.
  std::uint32_t frame = 0;
  const bool dropped = eventually([&] {
    output->publish(known_state(++frame));
    return output->status().transmit.motion_dropped > 0;
  });
  ASSERT_TRUE(dropped) << "no motion frame dropped after " << frame << " frame pairs";
  UniqueFd listener = open_listener("vcan1");
  ASSERT_TRUE(listener.valid());
  canfd_frame f{};
  EXPECT_TRUE(receive_id(listener, 0x100, f)) << "no status frame through the full queue";
  const auto status = output->status();
  EXPECT_EQ(status.transmit.other_dropped, 0u);
  EXPECT_FALSE(status.fault());
}

TEST(CanOutputOnVcan, ErrorFramesAndBusOffAreReportedAndClearedByTheRestart) {
  UniqueFd injector = open_listener("vcan0");
  ASSERT_TRUE(injector.valid());
  RecordingSink sink;
  auto output = output_on("vcan0", sink);
  output->start();
  ASSERT_TRUE(eventually([&] { return output->status().link == CanLinkState::error_active; }));

  ASSERT_TRUE(write_frame(injector, CAN_ERR_FLAG | CAN_ERR_CRTL,
                          {0, CAN_ERR_CRTL_TX_PASSIVE, 0, 0, 0, 0, 0, 0}));
  EXPECT_TRUE(eventually([&] { return output->status().link == CanLinkState::error_passive; }));
  EXPECT_FALSE(output->status().fault());

  ASSERT_TRUE(write_frame(injector, CAN_ERR_FLAG | CAN_ERR_BUSOFF, {0, 0, 0, 0, 0, 0, 0, 0}));
  ASSERT_TRUE(eventually([&] { return output->status().link == CanLinkState::bus_off; }));
  auto status = output->status();
  EXPECT_TRUE(status.fault());
  EXPECT_EQ(status.bus.bus_off_events, 1u);
  EXPECT_NE(status.last_error.find("restart-ms"), std::string::npos) << status.last_error;

  ASSERT_TRUE(write_frame(injector, CAN_ERR_FLAG | CAN_ERR_RESTARTED, {0, 0, 0, 0, 0, 0, 0, 0}));
  ASSERT_TRUE(eventually([&] { return output->status().link == CanLinkState::error_active; }));
  status = output->status();
  EXPECT_FALSE(status.fault());
  EXPECT_EQ(status.bus.error_frames, 3u);
  EXPECT_EQ(status.bus.restarts, 1u);
}

TEST(CanOutputOnVcan, SurvivesTheInterfaceGoingDownAndUp) {
  RecordingSink sink;
  auto output = output_on("vcan0", sink);
  output->start();
  ASSERT_TRUE(eventually([&] { return output->status().link == CanLinkState::error_active; }));

  ASSERT_TRUE(set_link_up("vcan0", false)) << std::strerror(errno);
  const bool went_down = eventually([&] { return output->status().fault(); });
  ASSERT_TRUE(set_link_up("vcan0", true)) << std::strerror(errno);
  ASSERT_TRUE(went_down) << "the output did not notice vcan0 going down";
  ASSERT_TRUE(eventually([&] { return !output->status().fault(); })) << output->status().last_error;
  EXPECT_GE(output->status().bus.reopens, 1u);

  UniqueFd listener = open_listener("vcan0");
  ASSERT_TRUE(listener.valid());
  output->publish(known_state(7));
  canfd_frame f{};
  EXPECT_TRUE(receive_id(listener, 0x101, f)) << "nothing sent after vcan0 came back";
}

// A USB adapter that is late at boot, or unplugged and plugged in again, is an interface that
// is missing and then appears with a new index. vcan7 is this test's own.
class OwnInterface : public ::testing::Test {
 protected:
  void TearDown() override { delete_link("vcan7"); }
  static bool create() { return add_vcan("vcan7") && set_link_up("vcan7", true); }
};

TEST_F(OwnInterface, AMissingInterfaceIsOpenedWhenItAppearsAndAgainWhenItComesBack) {
  RecordingSink sink;
  auto output = output_on("vcan7", sink);
  output->start();
  ASSERT_TRUE(eventually([&] { return !output->status().last_error.empty(); }));
  EXPECT_TRUE(output->status().fault());
  EXPECT_NE(output->status().last_error.find("vcan7"), std::string::npos);

  ASSERT_TRUE(create()) << std::strerror(errno);
  ASSERT_TRUE(eventually([&] { return !output->status().fault(); })) << "vcan7 never opened";
  {
    UniqueFd listener = open_listener("vcan7");
    canfd_frame f{};
    ASSERT_TRUE(listener.valid() && receive_id(listener, 0x100, f)) << "no status on vcan7";
  }

  ASSERT_TRUE(delete_link("vcan7")) << std::strerror(errno);
  ASSERT_TRUE(eventually([&] { return output->status().fault(); }))
      << "the output did not notice vcan7 vanishing";
  ASSERT_TRUE(create()) << std::strerror(errno);
  ASSERT_TRUE(eventually([&] { return !output->status().fault(); })) << output->status().last_error;
  UniqueFd listener = open_listener("vcan7");
  canfd_frame f{};
  EXPECT_TRUE(listener.valid() && receive_id(listener, 0x100, f)) << "no status on the new vcan7";
  EXPECT_EQ(output->status().bus.reopens, 1u);
}

// vcan starts with the CAN FD MTU (72); a classic controller's interface has 16.
class ClassicMtuOnVcan1 : public ::testing::Test {
 protected:
  void TearDown() override {
    set_link_up("vcan1", false);
    set_mtu("vcan1", CANFD_MTU);
    set_link_up("vcan1", true);
  }
};

TEST_F(ClassicMtuOnVcan1, FdFramesGoOutOnAnFdInterfaceAndAClassicOneIsRefused) {
  UniqueFd listener = open_listener("vcan1", true);
  ASSERT_TRUE(listener.valid());
  RecordingSink sink;
  auto output = output_on("vcan1", sink, true);
  output->start();
  output->publish(known_state(0x12345));
  canfd_frame f{};
  ssize_t size = 0;
  const auto deadline = std::chrono::steady_clock::now() + kDeadline;
  while (f.can_id != 0x101 && std::chrono::steady_clock::now() < deadline) {
    if (wait_readable(listener.get(), 100)) size = ::read(listener.get(), &f, sizeof f);
  }
  output.reset();
  ASSERT_EQ(f.can_id, 0x101u) << "no HG_LeftPosition on vcan1";
  EXPECT_EQ(size, static_cast<ssize_t>(CANFD_MTU));
  EXPECT_EQ(payload(f),
            (std::vector<std::uint8_t>{0x7B, 0x00, 0xD2, 0xFF, 0xDC, 0x05, 0x01, 0x45}));

  ASSERT_TRUE(set_link_up("vcan1", false) && set_mtu("vcan1", CAN_MTU) &&
              set_link_up("vcan1", true))
      << std::strerror(errno);
  drivers::SocketCanBus classic("vcan1", 0x100, true);
  EXPECT_FALSE(classic.reopen());
  EXPECT_NE(classic.last_error().find("CAN FD"), std::string::npos) << classic.last_error();
}

}  // namespace
}  // namespace handgrid::vm
