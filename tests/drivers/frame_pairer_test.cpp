// Pairing by capture time: tolerance, drops of unmatched frames, bounded memory.
#include "drivers/camera/frame_pairer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace handgrid::drivers {
namespace {

CameraFrame at(std::int64_t t_us) {
  CameraFrame f;
  f.t_us = t_us;
  return f;
}

TEST(FramePairer, PairsFramesWithinTolerance) {
  FramePairer pairer(8000);
  pairer.push(0, at(1000));
  EXPECT_FALSE(pairer.pop().has_value());
  pairer.push(1, at(4000));
  auto pair = pairer.pop();
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->frames[0].t_us, 1000);
  EXPECT_EQ(pair->frames[1].t_us, 4000);
  EXPECT_EQ(pair->t_us, 2500);
  EXPECT_EQ(pairer.counters().pairs, 1u);
}

TEST(FramePairer, DropsTheOlderFrameWhenTooFarApart) {
  FramePairer pairer(8000);
  pairer.push(0, at(0));
  pairer.push(0, at(16667));
  pairer.push(1, at(17000));  // camera 1 missed the frame at t=0
  auto pair = pairer.pop();
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->frames[0].t_us, 16667);
  EXPECT_EQ(pair->frames[1].t_us, 17000);
  EXPECT_EQ(pairer.counters().unpaired_dropped, 1u);
}

TEST(FramePairer, ToleranceIsInclusive) {
  FramePairer pairer(100);
  pairer.push(0, at(1000));
  pairer.push(1, at(1100));
  EXPECT_TRUE(pairer.pop().has_value());
  pairer.push(0, at(2000));
  pairer.push(1, at(2101));
  EXPECT_FALSE(pairer.pop().has_value());
  EXPECT_EQ(pairer.counters().unpaired_dropped, 1u);
}

TEST(FramePairer, ASilentCameraCostsDroppedFramesNotMemory) {
  FramePairer pairer(8000, 3);
  for (int i = 0; i < 100; ++i) pairer.push(0, at(i * 16667));
  EXPECT_FALSE(pairer.pop().has_value());
  EXPECT_EQ(pairer.counters().overflow_dropped, 97u);
  pairer.push(1, at(99 * 16667 + 10));
  auto pair = pairer.pop();
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->frames[0].t_us, 99 * 16667);
  EXPECT_EQ(pairer.counters().unpaired_dropped, 2u);  // the two older frames still held
}

// Two 60 Hz cameras with capture-time jitter of up to +-3 ms and a 2 ms offset, each missing
// some frames: pushed in arrival order, as the daemon's tracking loop takes them.
struct JitteredStreams {
  static constexpr int kFrames = 200;
  static constexpr std::int64_t kPeriodUs = 16667;
  static bool present(int camera, int i) { return camera == 0 ? i % 11 != 5 : i % 7 != 3; }
  static std::int64_t jitter_us(int camera, int i) {
    // A fixed pseudo-random sequence in [-3000, 3000].
    const unsigned h = static_cast<unsigned>(i * 2654435761u + camera * 40503u);
    return static_cast<std::int64_t>(h % 6001) - 3000;
  }
  static std::int64_t t_us(int camera, int i) {
    return i * kPeriodUs + (camera == 1 ? 2000 : 0) + jitter_us(camera, i);
  }
};

TEST(FramePairer, JitteredStreamsWithMissingFramesPairOnlyFramesOfOneMoment) {
  using S = JitteredStreams;
  // Within one moment the gap is at most 2 + 3 + 3 = 8 ms; to a neighbouring moment at least
  // 16.7 - 8 = 8.7 ms: half a period (8.333 ms) tells them apart.
  FramePairer pairer(8333, 4);
  std::vector<std::pair<std::int64_t, int>> arrivals;  // (time, camera), frame index in sequence
  std::vector<CameraFrame> frames[2];
  std::uint64_t both = 0, alone = 0;
  for (int i = 0; i < S::kFrames; ++i) {
    const bool p0 = S::present(0, i), p1 = S::present(1, i);
    both += p0 && p1;
    alone += p0 != p1;
    for (int c = 0; c < 2; ++c) {
      if (!S::present(c, i)) continue;
      arrivals.emplace_back(S::t_us(c, i), c * 1000 + i);
    }
  }
  std::sort(arrivals.begin(), arrivals.end());
  std::vector<FramePair> pairs;
  for (const auto& [t_us, code] : arrivals) {
    CameraFrame frame = at(t_us);
    frame.sequence = code % 1000;
    pairer.push(static_cast<std::size_t>(code / 1000), frame);
    while (auto pair = pairer.pop()) pairs.push_back(*pair);
  }
  ASSERT_EQ(pairs.size(), both);
  for (const auto& pair : pairs) {
    EXPECT_EQ(pair.frames[0].sequence, pair.frames[1].sequence) << "t " << pair.t_us;
  }
  // Every frame alone at its moment is dropped once its partner side has moved on; at most the
  // last few can still be waiting.
  const auto& c = pairer.counters();
  EXPECT_EQ(c.overflow_dropped, 0u);
  EXPECT_EQ(c.unpaired_dropped + pairer.pending(0) + pairer.pending(1), alone);
  EXPECT_LE(pairer.pending(0) + pairer.pending(1), 1u);
}

TEST(FramePairer, ACameraShiftedBeyondTheToleranceIsPairedWithTheWrongMoment) {
  // cam1's frames 10 ms late at 60 Hz: frame i of cam1 lies 10 ms after frame i of cam0 but only
  // 6.7 ms before frame i+1. At half a period (8.333 ms) the pairer silently pairs each with the
  // next moment (49 pairs, none of one moment); at 12 ms, with its own moment (50 of 50).
  struct Case {
    std::int64_t tolerance_us;
    std::uint64_t pairs, same_moment;
  };
  for (const Case& expected : {Case{8333, 49, 0}, Case{12000, 50, 50}}) {
    FramePairer pairer(expected.tolerance_us, 4);
    std::uint64_t same_moment = 0;
    auto take_pairs = [&] {
      while (auto pair = pairer.pop()) {
        same_moment += pair->frames[0].sequence == pair->frames[1].sequence;
      }
    };
    for (int i = 0; i < 50; ++i) {
      CameraFrame a = at(i * 16667), b = at(i * 16667 + 10000);
      a.sequence = b.sequence = i;
      pairer.push(0, a);
      take_pairs();
      pairer.push(1, b);
      take_pairs();
    }
    EXPECT_EQ(pairer.counters().pairs, expected.pairs) << expected.tolerance_us;
    EXPECT_EQ(same_moment, expected.same_moment) << expected.tolerance_us;
  }
}

TEST(FramePairer, SingleTakesTheOldestFrameOfOneCameraAlone) {
  FramePairer pairer(8333, 4);
  pairer.push(0, at(1000));
  pairer.push(0, at(17667));
  EXPECT_FALSE(pairer.pop());
  auto single = pairer.pop_single(0);
  ASSERT_TRUE(single);
  EXPECT_EQ(single->t_us, 1000);
  EXPECT_EQ(single->frames[0].t_us, 1000);
  EXPECT_TRUE(single->frames[1].image.empty());
  EXPECT_EQ(pairer.pending(0), 1u);
  EXPECT_FALSE(pairer.pop_single(1));
  EXPECT_EQ(pairer.counters().singles, 1u);
  EXPECT_EQ(pairer.counters().pairs, 0u);
}

}  // namespace
}  // namespace handgrid::drivers
