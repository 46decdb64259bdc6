// Pairing by capture time: tolerance, drops of unmatched frames, bounded memory.
#include "drivers/camera/frame_pairer.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace handgrid::drivers
