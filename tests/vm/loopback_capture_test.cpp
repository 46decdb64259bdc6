// Capture from v4l2loopback while a writer feeds it at a camera's frame rate: the set-up the
// V4L2 back end's tests will use to play simulated recordings into a "real" camera node.
#include <fcntl.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tests/vm/v4l2_device.hpp"

namespace handgrid::vm {
namespace {

constexpr unsigned kWidth = 320;
constexpr unsigned kHeight = 240;
constexpr std::size_t kFrameBytes = kWidth * kHeight * 2;
constexpr auto kFramePeriod = std::chrono::microseconds(33333);  // 30 frames a second
constexpr int kFrameTimeoutMs = 2000;

// Frame k is filled with one byte value, so a torn frame (parts of two) is seen at once.
unsigned char fill_of_frame(unsigned k) { return static_cast<unsigned char>(16 + k % 200); }

// Writes frames paced at kFramePeriod until stopped: v4l2loopback hands the capture side the
// very memory the writer fills, so an unpaced writer overwrites frames while they are read.
class PacedWriter {
 public:
  explicit PacedWriter(int fd) : fd_(fd), thread_([this] { run(); }) {}
  ~PacedWriter() {
    stop_ = true;
    thread_.join();
  }
  bool failed() const { return failed_; }
  unsigned written() const { return written_; }

 private:
  void run() {
    std::vector<unsigned char> frame(kFrameBytes);
    auto due = std::chrono::steady_clock::now();
    for (unsigned k = 0; !stop_; ++k) {
      std::memset(frame.data(), fill_of_frame(k), frame.size());
      if (::write(fd_, frame.data(), frame.size()) != static_cast<ssize_t>(frame.size())) {
        failed_ = true;
        return;
      }
      ++written_;
      due += kFramePeriod;
      std::this_thread::sleep_until(due);
    }
  }

  int fd_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> failed_{false};
  std::atomic<unsigned> written_{0};
  std::thread thread_;
};

TEST(LoopbackCapture, FramesOfAPacedWriterArriveWholeAndInOrder) {
  const auto nodes = video_nodes_of_driver("v4l2 loopback");
  ASSERT_EQ(nodes.size(), 5u) << "expected the five loopback cameras of devices.sh";
  UniqueFd output(::open(nodes[0].c_str(), O_RDWR));
  ASSERT_TRUE(output.valid()) << nodes[0] << ": " << std::strerror(errno);

  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_OUTPUT;
  fmt.fmt.pix.width = kWidth;
  fmt.fmt.pix.height = kHeight;
  fmt.fmt.pix.pixelformat = V4L2_PIX_FMT_YUYV;
  fmt.fmt.pix.field = V4L2_FIELD_NONE;
  fmt.fmt.pix.bytesperline = kWidth * 2;
  fmt.fmt.pix.sizeimage = kFrameBytes;
  ASSERT_EQ(xioctl(output.get(), VIDIOC_S_FMT, &fmt), 0) << std::strerror(errno);
  PacedWriter writer(output.get());
  // With exclusive_caps the node turns into a capture device once the first frame is written.
  while (writer.written() == 0 && !writer.failed()) std::this_thread::sleep_for(kFramePeriod);
  ASSERT_FALSE(writer.failed()) << "write to " << nodes[0] << ": " << std::strerror(errno);

  UniqueFd capture(::open(nodes[0].c_str(), O_RDWR | O_NONBLOCK));
  ASSERT_TRUE(capture.valid()) << std::strerror(errno);
  v4l2_capability cap{};
  ASSERT_EQ(xioctl(capture.get(), VIDIOC_QUERYCAP, &cap), 0);
  EXPECT_TRUE(cap.device_caps & V4L2_CAP_VIDEO_CAPTURE);
  v4l2_format got{};
  got.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  ASSERT_EQ(xioctl(capture.get(), VIDIOC_G_FMT, &got), 0) << std::strerror(errno);
  EXPECT_EQ(got.fmt.pix.width, kWidth);
  EXPECT_EQ(got.fmt.pix.height, kHeight);
  EXPECT_EQ(got.fmt.pix.pixelformat, V4L2_PIX_FMT_YUYV);

  MappedBuffers buffers(capture.get(), V4L2_BUF_TYPE_VIDEO_CAPTURE, 2);
  ASSERT_FALSE(buffers.empty()) << "VIDIOC_REQBUFS or mmap failed: " << std::strerror(errno);
  ASSERT_TRUE(start_capture(capture.get(), buffers))
      << "VIDIOC_QBUF or STREAMON: " << std::strerror(errno);

  int previous_fill = -1;
  for (int frame = 0; frame < 20; ++frame) {
    ASSERT_TRUE(wait_readable(capture.get(), kFrameTimeoutMs)) << "no frame " << frame;
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    ASSERT_EQ(xioctl(capture.get(), VIDIOC_DQBUF, &buf), 0) << std::strerror(errno);
    ASSERT_EQ(buf.bytesused, kFrameBytes);

    const unsigned char* pixels = buffers.data(buf.index);
    const unsigned char fill = pixels[0];
    std::size_t torn = 0;
    for (std::size_t i = 0; i < kFrameBytes; ++i) torn += pixels[i] != fill;
    EXPECT_EQ(torn, 0u) << "frame " << frame << " mixes two written frames";
    EXPECT_GT(fill, previous_fill) << "frame " << frame << " is older than the one before";
    previous_fill = fill;
    ASSERT_EQ(xioctl(capture.get(), VIDIOC_QBUF, &buf), 0);
  }
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  EXPECT_EQ(xioctl(capture.get(), VIDIOC_STREAMOFF, &type), 0);
  EXPECT_FALSE(writer.failed());
}

}  // namespace
}  // namespace handgrid::vm
