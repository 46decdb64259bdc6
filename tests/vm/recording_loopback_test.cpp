// A simulated recording played into the v4l2loopback camera at its frame rate reaches a capturing
// process frame by frame, byte for byte, in order: the camera the V4L2 back end's tests capture.
#include <fcntl.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <string_view>
#include <thread>

#include <gtest/gtest.h>

#include "tests/vm/recording_feeder.hpp"
#include "tests/vm/v4l2_device.hpp"

namespace handgrid::vm {
namespace {

// The recording's 640x480 frames as a camera set to 320x240 delivers them: what the tracker's
// scale space works on.
constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kFramesToCapture = 10;
constexpr int kFrameTimeoutMs = 2000;

TEST(RecordingLoopback, CapturedFramesAreTheRecordingsFramesInOrder) {
  const auto recording = formats::RecordingReader::open(HANDGRID_VM_RECORDING);
  const auto frames = recording_as_yuyv(recording, 0, kWidth, kHeight);
  ASSERT_GE(frames.size(), 60u);
  std::map<std::string_view, std::size_t> index_of;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    index_of.emplace(
        std::string_view(reinterpret_cast<const char*>(frames[i].data()), frames[i].size()), i);
  }
  ASSERT_EQ(index_of.size(), frames.size()) << "sensor noise makes every frame distinct";

  const auto nodes = video_nodes_of_driver("v4l2 loopback");
  ASSERT_EQ(nodes.size(), 5u) << "expected the five loopback cameras of devices.sh";
  const std::string& node = nodes[1];  // /dev/video11, the recordings' camera
  UniqueFd output(::open(node.c_str(), O_RDWR));
  ASSERT_TRUE(output.valid()) << node << ": " << std::strerror(errno);
  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_OUTPUT;
  fmt.fmt.pix.width = kWidth;
  fmt.fmt.pix.height = kHeight;
  fmt.fmt.pix.pixelformat = V4L2_PIX_FMT_YUYV;
  fmt.fmt.pix.field = V4L2_FIELD_NONE;
  fmt.fmt.pix.bytesperline = kWidth * 2;
  fmt.fmt.pix.sizeimage = frames[0].size();
  ASSERT_EQ(xioctl(output.get(), VIDIOC_S_FMT, &fmt), 0) << std::strerror(errno);

  RecordingFeeder feeder(output.get(), frames, recording.info().fps);
  while (feeder.written() == 0 && !feeder.failed()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_FALSE(feeder.failed()) << "write to " << node << ": " << std::strerror(errno);

  UniqueFd capture(::open(node.c_str(), O_RDWR | O_NONBLOCK));
  ASSERT_TRUE(capture.valid()) << std::strerror(errno);
  MappedBuffers buffers(capture.get(), V4L2_BUF_TYPE_VIDEO_CAPTURE, 2);
  ASSERT_FALSE(buffers.empty()) << "VIDIOC_REQBUFS or mmap failed: " << std::strerror(errno);
  ASSERT_TRUE(start_capture(capture.get(), buffers))
      << "VIDIOC_QBUF or STREAMON: " << std::strerror(errno);

  long previous = -1;
  for (int n = 0; n < kFramesToCapture; ++n) {
    ASSERT_TRUE(wait_readable(capture.get(), kFrameTimeoutMs)) << "no frame " << n;
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    ASSERT_EQ(xioctl(capture.get(), VIDIOC_DQBUF, &buf), 0) << std::strerror(errno);
    ASSERT_EQ(buf.bytesused, frames[0].size());
    const auto found = index_of.find(
        std::string_view(reinterpret_cast<const char*>(buffers.data(buf.index)), buf.bytesused));
    ASSERT_NE(found, index_of.end()) << "captured frame " << n << " is none of the recording's";
    EXPECT_GT(static_cast<long>(found->second), previous) << "captured frame " << n;
    previous = static_cast<long>(found->second);
    ASSERT_EQ(xioctl(capture.get(), VIDIOC_QBUF, &buf), 0);
  }
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  EXPECT_EQ(xioctl(capture.get(), VIDIOC_STREAMOFF, &type), 0);
  EXPECT_FALSE(feeder.failed());
}

}  // namespace
}  // namespace handgrid::vm
