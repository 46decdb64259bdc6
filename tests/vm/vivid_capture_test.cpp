// V4L2 memory-mapped capture from vivid, the kernel's virtual camera: the interface the V4L2
// camera back end will use, with the properties the frame pairer relies on.
#include <fcntl.h>
#include <time.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include <gtest/gtest.h>

#include "tests/vm/v4l2_device.hpp"

namespace handgrid::vm {
namespace {

constexpr unsigned kWidth = 640;
constexpr unsigned kHeight = 480;
constexpr int kFrameTimeoutMs = 5000;

std::int64_t monotonic_now_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1000000LL + ts.tv_nsec / 1000;
}

TEST(VividCapture, TwoCamerasArePresent) { EXPECT_EQ(video_nodes_of_driver("vivid").size(), 2u); }

TEST(VividCapture, MmapStreamingDeliversWholeFramesInOrderWithMonotonicTimes) {
  const auto nodes = video_nodes_of_driver("vivid");
  ASSERT_FALSE(nodes.empty()) << "no vivid capture node";
  UniqueFd fd(::open(nodes[0].c_str(), O_RDWR | O_NONBLOCK));
  ASSERT_TRUE(fd.valid()) << nodes[0] << ": " << std::strerror(errno);

  v4l2_capability cap{};
  ASSERT_EQ(xioctl(fd.get(), VIDIOC_QUERYCAP, &cap), 0);
  EXPECT_TRUE(cap.device_caps & V4L2_CAP_VIDEO_CAPTURE);
  EXPECT_TRUE(cap.device_caps & V4L2_CAP_STREAMING);

  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  fmt.fmt.pix.width = kWidth;
  fmt.fmt.pix.height = kHeight;
  fmt.fmt.pix.pixelformat = V4L2_PIX_FMT_YUYV;
  fmt.fmt.pix.field = V4L2_FIELD_NONE;
  ASSERT_EQ(xioctl(fd.get(), VIDIOC_S_FMT, &fmt), 0) << std::strerror(errno);
  ASSERT_EQ(fmt.fmt.pix.width, kWidth);
  ASSERT_EQ(fmt.fmt.pix.height, kHeight);
  ASSERT_EQ(fmt.fmt.pix.pixelformat, V4L2_PIX_FMT_YUYV);
  ASSERT_EQ(fmt.fmt.pix.bytesperline, kWidth * 2);

  MappedBuffers buffers(fd.get(), V4L2_BUF_TYPE_VIDEO_CAPTURE, 4);
  ASSERT_GE(buffers.size(), 2u) << "VIDIOC_REQBUFS or mmap failed: " << std::strerror(errno);
  ASSERT_TRUE(start_capture(fd.get(), buffers))
      << "VIDIOC_QBUF or STREAMON: " << std::strerror(errno);

  std::int64_t previous_sequence = -1;
  std::int64_t previous_t_us = -1;
  for (int frame = 0; frame < 8; ++frame) {
    ASSERT_TRUE(wait_readable(fd.get(), kFrameTimeoutMs)) << "no frame " << frame;
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    ASSERT_EQ(xioctl(fd.get(), VIDIOC_DQBUF, &buf), 0) << std::strerror(errno);

    EXPECT_EQ(buf.bytesused, kWidth * kHeight * 2);
    EXPECT_EQ(buf.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK, V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC);
    EXPECT_GT(static_cast<std::int64_t>(buf.sequence), previous_sequence);
    const std::int64_t t_us = buf.timestamp.tv_sec * 1000000LL + buf.timestamp.tv_usec;
    EXPECT_GT(t_us, previous_t_us);
    // vivid stamps the frame's ideal end, which can lie a few frame periods past delivery in a
    // slow emulated guest; one second apart tells CLOCK_MONOTONIC from any other clock.
    EXPECT_NEAR(t_us, monotonic_now_us(), 1000000) << "timestamp is not on CLOCK_MONOTONIC";
    previous_sequence = buf.sequence;
    previous_t_us = t_us;

    // vivid's default pattern is 75% colour bars, white at the left and black at the right:
    // luma about 180 and 16 in the middle row (the top rows carry vivid's text overlay).
    const unsigned char* row = buffers.data(buf.index) + (kHeight / 2) * kWidth * 2;
    EXPECT_NEAR(row[2 * 8], 180, 8) << "frame " << frame;
    EXPECT_NEAR(row[2 * (kWidth - 8)], 16, 8) << "frame " << frame;

    ASSERT_EQ(xioctl(fd.get(), VIDIOC_QBUF, &buf), 0);
  }
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  EXPECT_EQ(xioctl(fd.get(), VIDIOC_STREAMOFF, &type), 0);
}

}  // namespace
}  // namespace handgrid::vm
