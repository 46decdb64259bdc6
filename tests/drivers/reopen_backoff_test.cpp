// The reopen delays of a lost camera.
#include "drivers/camera/reopen_backoff.hpp"

#include <gtest/gtest.h>

namespace handgrid::drivers {
namespace {

using std::chrono::milliseconds;

TEST(ReopenBackoff, DoublesUpToTheCeilingAndStartsOverAfterASuccess) {
  ReopenBackoff backoff(milliseconds(250), milliseconds(1500));
  EXPECT_EQ(backoff.next_delay(), milliseconds(250));
  EXPECT_EQ(backoff.next_delay(), milliseconds(500));
  EXPECT_EQ(backoff.next_delay(), milliseconds(1000));
  EXPECT_EQ(backoff.next_delay(), milliseconds(1500));
  EXPECT_EQ(backoff.next_delay(), milliseconds(1500));
  backoff.reset();
  EXPECT_EQ(backoff.next_delay(), milliseconds(250));
}

}  // namespace
}  // namespace handgrid::drivers
