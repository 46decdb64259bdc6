// Motion-JPEG through the V4L2 back end: a v4l2loopback camera fed JPEG frames (vivid offers
// raw formats only) is decoded to what OpenCV's decoder makes of the same frames; when the
// writer stops, the stalled stream marks the camera lost.
#include <fcntl.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "drivers/camera/v4l2/v4l2_camera.hpp"
#include "tests/vm/recording_feeder.hpp"
#include "tests/vm/v4l2_device.hpp"

namespace handgrid::vm {
namespace {

using namespace std::chrono_literals;

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kFrames = 90;
constexpr int kFps = 30;

// Frame k: a gradient with a bright square whose position tells k apart from its neighbours.
cv::Mat synthetic_frame(int k) {
  cv::Mat bgr(kHeight, kWidth, CV_8UC3);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<unsigned char>(x * 255 / kWidth),
                                          static_cast<unsigned char>(y * 255 / kHeight), 96);
    }
  }
  cv::rectangle(bgr, cv::Rect(8 + 3 * k, 100, 24, 24), cv::Scalar(250, 250, 250), cv::FILLED);
  return bgr;
}

double mean_abs_difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  const cv::Scalar m = cv::mean(diff);
  return (m[0] + m[1] + m[2]) / 3;
}

TEST(MjpegLoopback, FramesDecodeAsOpenCvDecodesThemInOrderAndAStallIsALoss) {
  EncodedFrames jpegs;
  std::vector<cv::Mat> references;
  for (int k = 0; k < kFrames; ++k) {
    jpegs.emplace_back();
    cv::imencode(".jpg", synthetic_frame(k), jpegs.back(), {cv::IMWRITE_JPEG_QUALITY, 80});
    references.push_back(cv::imdecode(jpegs.back(), cv::IMREAD_COLOR));
  }
  const std::string node = video_node_of_card("handgrid-mjpeg");
  ASSERT_FALSE(node.empty()) << "no loopback camera handgrid-mjpeg (devices.sh)";
  UniqueFd output(::open(node.c_str(), O_RDWR));
  ASSERT_TRUE(output.valid()) << node << ": " << std::strerror(errno);
  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_OUTPUT;
  fmt.fmt.pix.width = kWidth;
  fmt.fmt.pix.height = kHeight;
  fmt.fmt.pix.pixelformat = V4L2_PIX_FMT_MJPEG;
  fmt.fmt.pix.field = V4L2_FIELD_NONE;
  fmt.fmt.pix.sizeimage = kWidth * kHeight * 2;  // room for the largest frame
  ASSERT_EQ(xioctl(output.get(), VIDIOC_S_FMT, &fmt), 0) << std::strerror(errno);

  // One frame first turns the node into a camera, so capture streams before the frames play.
  ASSERT_EQ(::write(output.get(), jpegs[0].data(), jpegs[0].size()),
            static_cast<ssize_t>(jpegs[0].size()))
      << "write to " << node << ": " << std::strerror(errno);

  drivers::V4l2CameraConfig config;
  config.device = node;
  config.mode = {drivers::CaptureFormat::mjpeg, kWidth, kHeight, kFps};
  config.lock_controls = false;
  config.stall_timeout = 5000ms;
  drivers::V4l2Camera camera(config);
  camera.start();
  ASSERT_EQ(camera.health().state, drivers::CameraState::streaming) << camera.health().detail;
  RecordingFeeder feeder(output.get(), jpegs, kFps);

  // Every frame until the feeder has played all 90 (3 s) and the stalled stream ends capture.
  // The capture side maps the writer's own buffers, and a loaded emulated guest reads late: a
  // frame the next one has half overwritten matches none, and skipped frames are normal.
  int previous = -1, matched = 0, captured = 0;
  drivers::CameraFrame frame;
  auto status = drivers::CaptureStatus::frame;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < deadline) {
    status = camera.next(frame, 10000ms);
    if (status != drivers::CaptureStatus::frame) break;
    ++captured;
    ASSERT_EQ(frame.image.size(), cv::Size(kWidth, kHeight));
    int best = -1;
    double best_difference = 1e9;
    for (int k = 0; k < kFrames; ++k) {
      const double d = mean_abs_difference(frame.image, references[k]);
      if (d < best_difference) best_difference = d, best = k;
    }
    // The same libjpeg decodes both: identical.
    if (best_difference > 0.01) continue;
    EXPECT_GE(best, previous) << "captured frame " << captured;  // the priming frame comes twice
    previous = best;
    ++matched;
  }
  EXPECT_GE(matched, 5) << "of " << captured << " captured frames";
  EXPECT_GE(matched, captured / 2) << "most frames are whole";
  ASSERT_EQ(status, drivers::CaptureStatus::lost);
  EXPECT_NE(camera.health().detail.find("stalled"), std::string::npos) << camera.health().detail;
  EXPECT_FALSE(feeder.failed());
}

}  // namespace
}  // namespace handgrid::vm
