// The CAN transmit queue under a full kernel queue: oldest motion frames go first, never the
// status or action frames while motion frames are left.
#include "drivers/can/can_transmit_queue.hpp"

#include "tests/drivers/can/fake_can_bus.hpp"

#include <gtest/gtest.h>

namespace handgrid::drivers {
namespace {

CanFrame numbered(std::uint32_t id, std::uint8_t n) {
  CanFrame f;
  f.id = id;
  f.size = 1;
  f.data[0] = n;
  return f;
}

TEST(CanTransmitQueue, SendsInOrderWhileTheBusTakesFrames) {
  testing::FakeCanBus bus;
  ASSERT_TRUE(bus.reopen());
  CanTransmitQueue queue(4);
  queue.push(numbered(0x100, 1), CanFrameKind::other);
  queue.push(numbered(0x101, 2), CanFrameKind::motion);
  EXPECT_EQ(queue.flush(bus), CanSendResult::sent);
  EXPECT_TRUE(queue.empty());
  const auto sent = bus.take_sent();
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[0], numbered(0x100, 1));
  EXPECT_EQ(sent[1], numbered(0x101, 2));
  EXPECT_EQ(queue.counters().sent, 2u);
}

TEST(CanTransmitQueue, FullQueueDropsTheOldestMotionFrame) {
  testing::FakeCanBus bus;
  ASSERT_TRUE(bus.reopen());
  bus.set_full(true);
  CanTransmitQueue queue(3);
  queue.push(numbered(0x100, 1), CanFrameKind::other);
  queue.push(numbered(0x101, 2), CanFrameKind::motion);
  queue.push(numbered(0x101, 3), CanFrameKind::motion);
  EXPECT_EQ(queue.flush(bus), CanSendResult::queue_full);
  queue.push(numbered(0x101, 4), CanFrameKind::motion);  // pushes out motion 2
  queue.push(numbered(0x105, 5), CanFrameKind::other);   // pushes out motion 3
  EXPECT_EQ(queue.size(), 3u);
  EXPECT_EQ(queue.counters().motion_dropped, 2u);
  EXPECT_EQ(queue.counters().other_dropped, 0u);

  bus.set_full(false);
  EXPECT_EQ(queue.flush(bus), CanSendResult::sent);
  const auto sent = bus.take_sent();
  ASSERT_EQ(sent.size(), 3u);
  EXPECT_EQ(sent[0], numbered(0x100, 1));
  EXPECT_EQ(sent[1], numbered(0x101, 4));
  EXPECT_EQ(sent[2], numbered(0x105, 5));
}

TEST(CanTransmitQueue, WithNoMotionLeftANewMotionFrameIsTheOneDropped) {
  testing::FakeCanBus bus;
  ASSERT_TRUE(bus.reopen());
  bus.set_full(true);
  CanTransmitQueue queue(2);
  queue.push(numbered(0x100, 1), CanFrameKind::other);
  queue.push(numbered(0x105, 2), CanFrameKind::other);
  queue.push(numbered(0x101, 3), CanFrameKind::motion);
  EXPECT_EQ(queue.counters().motion_dropped, 1u);
  queue.push(numbered(0x100, 4), CanFrameKind::other);
  EXPECT_EQ(queue.counters().other_dropped, 1u);
  bus.set_full(false);
  queue.flush(bus);
  const auto sent = bus.take_sent();
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[0], numbered(0x105, 2));
  EXPECT_EQ(sent[1], numbered(0x100, 4));
}

TEST(CanTransmitQueue, ABusThatIsDownEmptiesTheQueue) {
  testing::FakeCanBus bus;
  CanTransmitQueue queue(4);
  queue.push(numbered(0x100, 1), CanFrameKind::other);
  queue.push(numbered(0x101, 2), CanFrameKind::motion);
  EXPECT_EQ(queue.flush(bus), CanSendResult::down);
  EXPECT_TRUE(queue.empty());
  EXPECT_EQ(queue.counters().discarded_down, 2u);
}

}  // namespace
}  // namespace handgrid::drivers
