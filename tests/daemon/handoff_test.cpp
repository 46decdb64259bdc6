// The two hand-offs of the data path: the bounded frame queue and the snapshot triple buffer.
#include "daemon/pipeline/frame_queue.hpp"
#include "daemon/pipeline/snapshot_buffer.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace handgrid::daemon {
namespace {

TEST(FrameQueue, LiveSourceKeepsTheNewestWhenFull) {
  FrameQueue<int> queue(2);
  queue.push(1, WhenFull::drop_oldest);
  queue.push(2, WhenFull::drop_oldest);
  queue.push(3, WhenFull::drop_oldest);
  EXPECT_EQ(queue.dropped(), 1u);
  EXPECT_EQ(queue.pop_for(std::chrono::milliseconds(0)), 2);
  EXPECT_EQ(queue.pop_for(std::chrono::milliseconds(0)), 3);
  EXPECT_FALSE(queue.pop_for(std::chrono::milliseconds(0)).has_value());
}

TEST(FrameQueue, NonLiveSourceWaitsForSpaceAndLosesNothing) {
  FrameQueue<int> queue(2);
  std::thread producer([&] {
    for (int i = 0; i < 100; ++i) queue.push(i, WhenFull::wait);
  });
  std::vector<int> received;
  while (received.size() < 100) {
    if (auto v = queue.pop_for(std::chrono::seconds(10))) received.push_back(*v);
  }
  producer.join();
  EXPECT_EQ(queue.dropped(), 0u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(received[i], i);
}

TEST(FrameQueue, CloseWakesAWaitingConsumerAndProducer) {
  FrameQueue<int> queue(1);
  queue.push(1, WhenFull::wait);
  bool pushed = true;
  std::thread producer([&] { pushed = queue.push(2, WhenFull::wait); });
  std::thread closer([&] { queue.close(); });
  producer.join();
  closer.join();
  EXPECT_FALSE(pushed);
  EXPECT_EQ(queue.pop_for(std::chrono::hours(1)), 1);
  EXPECT_FALSE(queue.pop_for(std::chrono::hours(1)).has_value());
}

struct Sample {
  std::uint64_t a = 0;
  std::uint64_t b = 0;  // always equal to a in a consistent snapshot
};

TEST(SnapshotBuffer, ReaderSeesTheLatestPublished) {
  SnapshotBuffer<Sample> buffer;
  EXPECT_EQ(buffer.latest().a, 0u);
  for (std::uint64_t i = 1; i <= 3; ++i) {
    buffer.next() = {i, i};
    buffer.publish();
  }
  EXPECT_EQ(buffer.latest().a, 3u);
  EXPECT_EQ(buffer.latest().a, 3u);  // reading again without a publish keeps the value
}

TEST(SnapshotBuffer, ConcurrentReaderNeverSeesATornOrOlderSnapshot) {
  SnapshotBuffer<Sample> buffer;
  constexpr std::uint64_t kCount = 200000;
  std::thread writer([&] {
    for (std::uint64_t i = 1; i <= kCount; ++i) {
      Sample& s = buffer.next();
      s.a = i;
      s.b = i;
      buffer.publish();
    }
  });
  std::uint64_t last = 0;
  bool consistent = true, monotonic = true;
  while (last < kCount) {
    const Sample& s = buffer.latest();
    consistent = consistent && s.a == s.b;
    monotonic = monotonic && s.a >= last;
    last = s.a;
  }
  writer.join();
  EXPECT_TRUE(consistent);
  EXPECT_TRUE(monotonic);
}

}  // namespace
}  // namespace handgrid::daemon
