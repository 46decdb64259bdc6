// The CAN output's schedule and its reactions to the bus, driven through service() at chosen
// times on an in-memory bus.
#include "drivers/can/can_output.hpp"

#include "tests/drivers/can/fake_can_bus.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>
#include <vector>

namespace handgrid::drivers {
namespace {

using std::chrono::milliseconds;
using Clock = CanOutput::Clock;

class RecordingSink final : public ControllerCommandSink {
 public:
  void submit(const ControllerCommand& command) override { commands.push_back(command); }
  std::vector<ControllerCommand> commands;
};

std::vector<std::uint32_t> ids(const std::vector<CanFrame>& frames) {
  std::vector<std::uint32_t> out;
  for (const CanFrame& f : frames) out.push_back(f.id);
  std::sort(out.begin(), out.end());
  return out;
}

std::size_t count_id(const std::vector<CanFrame>& frames, std::uint32_t id) {
  return static_cast<std::size_t>(
      std::count_if(frames.begin(), frames.end(), [id](const CanFrame& f) { return f.id == id; }));
}

ApplianceState tracked(std::uint32_t frame_counter) {
  ApplianceState s;
  s.health = Health::running;
  s.frame_counter = frame_counter;
  s.left.valid = true;
  s.right.valid = true;
  return s;
}

class CanOutputTest : public ::testing::Test {
 protected:
  CanOutputTest() {
    auto owned = std::make_unique<testing::FakeCanBus>();
    bus = owned.get();
    output = std::make_unique<CanOutput>(0x100, std::move(owned), sink);
  }
  Clock::time_point at(int ms) const { return t0 + milliseconds(ms); }

  const Clock::time_point t0 = Clock::time_point() + std::chrono::hours(1);
  RecordingSink sink;
  testing::FakeCanBus* bus = nullptr;
  std::unique_ptr<CanOutput> output;
};

TEST_F(CanOutputTest, StatusGoesOutEveryHundredMillisecondsWithAnAliveCounter) {
  output->service(at(0));
  output->service(at(50));
  output->service(at(100));
  output->service(at(199));
  output->service(at(200));
  const auto sent = bus->take_sent();
  ASSERT_EQ(ids(sent), (std::vector<std::uint32_t>{0x100, 0x100, 0x100}));
  EXPECT_EQ(sent[0].data[1] >> 4, 0);
  EXPECT_EQ(sent[1].data[1] >> 4, 1);
  EXPECT_EQ(sent[2].data[1] >> 4, 2);
  EXPECT_EQ(output->next_deadline(), at(300));
}

TEST_F(CanOutputTest, MotionFramesGoOutOncePerTrackedFramePair) {
  output->service(at(0));
  bus->take_sent();
  output->publish(tracked(7));
  output->service(at(10));
  auto sent = bus->take_sent();
  EXPECT_EQ(ids(sent), (std::vector<std::uint32_t>{0x101, 0x102, 0x103, 0x104, 0x105, 0x106}));

  output->publish(tracked(7));  // same frame pair published again
  output->service(at(20));
  EXPECT_TRUE(bus->take_sent().empty());

  output->publish(tracked(8));
  output->service(at(30));
  sent = bus->take_sent();
  EXPECT_EQ(ids(sent), (std::vector<std::uint32_t>{0x101, 0x102, 0x103, 0x104}));
  EXPECT_EQ(sent[0].data[7], 8);
}

TEST_F(CanOutputTest, ActionFramesGoOutOnChangeAndOnceASecond) {
  ApplianceState s = tracked(1);
  output->publish(s);
  output->service(at(0));
  EXPECT_EQ(count_id(bus->take_sent(), 0x105), 1u);

  s.left.action_confidence = 0.7;  // confidence alone is no event
  output->publish(s);
  output->service(at(10));
  EXPECT_EQ(count_id(bus->take_sent(), 0x105), 0u);

  s.left.action = Action::reach_cube;
  s.left.action_decided = true;
  output->publish(s);
  output->service(at(20));
  auto sent = bus->take_sent();
  EXPECT_EQ(count_id(sent, 0x105), 1u);
  EXPECT_EQ(count_id(sent, 0x106), 0u);

  output->service(at(1000));  // right hand: a second since its last frame
  sent = bus->take_sent();
  EXPECT_EQ(count_id(sent, 0x106), 1u);
  EXPECT_EQ(count_id(sent, 0x105), 0u);
  output->service(at(1020));
  EXPECT_EQ(count_id(bus->take_sent(), 0x105), 1u);
}

TEST_F(CanOutputTest, CommandsReachTheSink) {
  const auto frame = [](std::uint32_t id, std::vector<std::uint8_t> data) {
    CanFrame f;
    f.id = id;
    f.size = static_cast<std::uint8_t>(data.size());
    std::copy(data.begin(), data.end(), f.data.begin());
    return f;
  };
  output->service(at(0));
  bus->queue_incoming(frame(0x110, {0x00}));
  bus->queue_incoming(frame(0x111, {0x00}));  // no-op
  bus->queue_incoming(frame(0x112, {0x02}));
  bus->queue_incoming(frame(0x113, {0x05, 0x00}));
  bus->queue_incoming(frame(0x113, {0x05}));  // too short
  output->service(at(1));
  using Kind = ControllerCommand::Kind;
  ASSERT_EQ(sink.commands.size(), 3u);
  EXPECT_EQ(sink.commands[0].kind, Kind::set_tracking);
  EXPECT_EQ(sink.commands[0].value, 0u);
  EXPECT_EQ(sink.commands[1].kind, Kind::select_task_model);
  EXPECT_EQ(sink.commands[1].value, 2u);
  EXPECT_EQ(sink.commands[2].kind, Kind::heartbeat);
  EXPECT_EQ(sink.commands[2].value, 5u);
  EXPECT_EQ(output->status().commands_received, 4u);
  EXPECT_EQ(output->status().commands_too_short, 1u);
}

TEST_F(CanOutputTest, AFullBusDropsTheOldestMotionFramesAndKeepsTheRest) {
  output->service(at(0));
  bus->take_sent();
  bus->set_full(true);
  for (std::uint32_t frame = 1; frame <= 10; ++frame) {
    output->publish(tracked(frame));
    output->service(at(static_cast<int>(frame)));
    EXPECT_EQ(output->next_deadline(), at(static_cast<int>(frame)) + CanOutput::kRetryPeriod);
  }
  // 40 motion frames and 2 action frames against 16 places: 26 motion frames are dropped.
  const CanOutputStatus full = output->status();
  EXPECT_EQ(full.transmit.motion_dropped, 26u);
  EXPECT_EQ(full.transmit.other_dropped, 0u);

  bus->set_full(false);
  output->service(at(20));
  const auto sent = bus->take_sent();
  ASSERT_EQ(sent.size(), 16u);
  EXPECT_EQ(count_id(sent, 0x105), 1u);
  EXPECT_EQ(count_id(sent, 0x106), 1u);
  // The newest frame pair's four frames are all there.
  EXPECT_EQ(std::count_if(sent.begin(), sent.end(),
                          [](const CanFrame& f) { return f.id <= 0x104 && f.data[7] == 10; }),
            4);
  EXPECT_EQ(output->status().transmit.sent, 17u);  // with the first status frame
}

TEST_F(CanOutputTest, AClosedBusIsReportedAndReopenedEveryHalfSecond) {
  bus->set_can_open(false);
  output->publish(tracked(1));
  output->service(at(0));
  EXPECT_TRUE(output->status().fault());
  EXPECT_EQ(bus->reopens(), 1);
  output->service(at(100));
  EXPECT_EQ(bus->reopens(), 1);
  EXPECT_EQ(output->next_deadline(), at(200));  // status schedule continues while down

  bus->set_can_open(true);
  output->service(at(500));
  EXPECT_EQ(bus->reopens(), 2);
  EXPECT_FALSE(output->status().fault());
  auto sent = bus->take_sent();
  EXPECT_EQ(count_id(sent, 0x100), 1u);
  EXPECT_EQ(count_id(sent, 0x101), 1u);
  EXPECT_EQ(count_id(sent, 0x105), 1u);

  bus->go_down();
  output->publish(tracked(2));
  output->service(at(600));
  EXPECT_TRUE(output->status().fault());
  output->service(at(1100));
  EXPECT_FALSE(output->status().fault());
  sent = bus->take_sent();
  // After a reopen the controller gets the actions again at once, not a second later.
  EXPECT_EQ(count_id(sent, 0x105), 1u);
  EXPECT_EQ(count_id(sent, 0x106), 1u);
  EXPECT_EQ(count_id(sent, 0x101), 1u);
}

TEST(CanOutputThread, SendsFromItsOwnThreadAndALastStatusOnStop) {
  auto owned = std::make_unique<testing::FakeCanBus>();
  testing::FakeCanBus* bus = owned.get();
  RecordingSink sink;
  CanOutput output(0x100, std::move(owned), sink);
  output.start();
  output.publish(tracked(1));
  std::vector<CanFrame> sent;
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  while (count_id(sent, 0x101) == 0 && Clock::now() < deadline) {
    const auto more = bus->take_sent();
    sent.insert(sent.end(), more.begin(), more.end());
    std::this_thread::sleep_for(milliseconds(5));
  }
  ASSERT_EQ(count_id(sent, 0x101), 1u) << "no position frame within 20 s";

  ApplianceState stopping = tracked(1);
  stopping.health = Health::stopping;
  output.publish(stopping);
  output.stop();
  sent = bus->take_sent();
  ASSERT_FALSE(sent.empty());
  EXPECT_EQ(sent.back().id, 0x100u);
  EXPECT_EQ(sent.back().data[0], static_cast<std::uint8_t>(Health::stopping));
}

TEST(CanOutputConstruction, RefusesABaseThatPushesCommandsPastElevenBits) {
  RecordingSink sink;
  EXPECT_THROW(CanOutput(0x7ED, std::make_unique<testing::FakeCanBus>(), sink),
               std::invalid_argument);
}

}  // namespace
}  // namespace handgrid::drivers
