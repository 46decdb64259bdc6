// The MJPEG decoder against OpenCV's own decoder (cv::imdecode), and its DCT-domain scaling
// against decoding in full and shrinking with cv::resize INTER_AREA: the image the tracker's
// scale space would have made.
#include "drivers/camera/mjpeg/mjpeg_decoder.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace handgrid::drivers {
namespace {

// A real photograph of a hand (Debian's opencv-doc), shrunk to a camera's 640x480 and encoded as
// baseline JPEG (4:2:0 chroma, OpenCV's only choice here) at a camera's quality.
std::vector<unsigned char> camera_jpeg(int quality = 85) {
  const cv::Mat photo =
      cv::imread("/usr/share/doc/opencv-doc/opencv4/html/handSrc.jpg", cv::IMREAD_COLOR);
  EXPECT_FALSE(photo.empty()) << "handSrc.jpg is missing: install opencv-doc";
  cv::Mat frame;
  cv::resize(photo, frame, cv::Size(640, 480), 0, 0, cv::INTER_AREA);
  std::vector<unsigned char> jpeg;
  cv::imencode(".jpg", frame, jpeg, {cv::IMWRITE_JPEG_QUALITY, quality});
  return jpeg;
}

double mean_abs_difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  const cv::Scalar mean = cv::mean(diff);
  double sum = 0;
  for (int c = 0; c < a.channels(); ++c) sum += mean[c];
  return sum / a.channels();
}

class MjpegQuality : public ::testing::TestWithParam<int> {};

TEST_P(MjpegQuality, FullSizeBgrIsOpenCvsDecode) {
  const auto jpeg = camera_jpeg(GetParam());
  const cv::Mat reference = cv::imdecode(jpeg, cv::IMREAD_COLOR);
  MjpegDecoder decoder;
  cv::Mat bgr;
  decoder.decode(jpeg.data(), jpeg.size(), PixelFormat::bgr24, 1, bgr);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  ASSERT_EQ(bgr.size(), cv::Size(640, 480));
  // Both run libjpeg's accurate integer IDCT with fancy upsampling: measured identical.
  EXPECT_LT(mean_abs_difference(bgr, reference), 0.01);
}

TEST_P(MjpegQuality, ScaledBgrIsCloseToAnAreaShrunkFullDecode) {
  const auto jpeg = camera_jpeg(GetParam());
  const cv::Mat reference = cv::imdecode(jpeg, cv::IMREAD_COLOR);
  MjpegDecoder decoder;
  for (int denom : {2, 4, 8}) {
    cv::Mat scaled, expected;
    decoder.decode(jpeg.data(), jpeg.size(), PixelFormat::bgr24, denom, scaled);
    ASSERT_EQ(scaled.size(), cv::Size(640 / denom, 480 / denom)) << "1/" << denom;
    cv::resize(reference, expected, scaled.size(), 0, 0, cv::INTER_AREA);
    // The DCT-domain shrink keeps the low frequencies where an area average blurs a little;
    // measured 0.12 to 0.27 grey levels of 255 on this photograph.
    EXPECT_LT(mean_abs_difference(scaled, expected), 1.0) << "1/" << denom;
  }
}

TEST_P(MjpegQuality, I420IsOpenCvsConversionOfTheDecodedImage) {
  const auto jpeg = camera_jpeg(GetParam());
  const cv::Mat reference = cv::imdecode(jpeg, cv::IMREAD_COLOR);
  MjpegDecoder decoder;
  for (int denom : {1, 2}) {
    cv::Mat i420, small, expected;
    decoder.decode(jpeg.data(), jpeg.size(), PixelFormat::yuv420, denom, i420);
    ASSERT_EQ(i420.type(), CV_8UC1);
    ASSERT_EQ(i420.size(), cv::Size(640 / denom, 480 / denom * 3 / 2)) << "1/" << denom;
    cv::resize(reference, small, cv::Size(640 / denom, 480 / denom), 0, 0, cv::INTER_AREA);
    cv::cvtColor(small, expected, cv::COLOR_BGR2YUV_I420);
    // Measured 0.16 to 0.29: rounding, and the BGR image's clipping of saturated colours.
    EXPECT_LT(mean_abs_difference(i420, expected), 1.0) << "1/" << denom;
    // And back: OpenCV reads the planes as the picture they came from.
    cv::Mat bgr_again;
    cv::cvtColor(i420, bgr_again, cv::COLOR_YUV2BGR_I420);
    // Measured 0.54 to 0.76: mostly the chroma subsampling of the round trip.
    EXPECT_LT(mean_abs_difference(bgr_again, small), 1.5) << "1/" << denom;
  }
}

INSTANTIATE_TEST_SUITE_P(Camera, MjpegQuality, ::testing::Values(60, 85, 95));

TEST(MjpegDecoder, ReusesTheOutputBufferFromFrameToFrame) {
  const auto jpeg = camera_jpeg();
  MjpegDecoder decoder;
  cv::Mat bgr;
  decoder.decode(jpeg.data(), jpeg.size(), PixelFormat::bgr24, 2, bgr);
  const unsigned char* first = bgr.data;
  decoder.decode(jpeg.data(), jpeg.size(), PixelFormat::bgr24, 2, bgr);
  EXPECT_EQ(bgr.data, first);
}

TEST(MjpegDecoder, GarbageThrowsAndTheDecoderStillWorksAfterwards) {
  const std::vector<unsigned char> garbage(1000, 0x5a);
  MjpegDecoder decoder;
  cv::Mat bgr;
  EXPECT_THROW(decoder.decode(garbage.data(), garbage.size(), PixelFormat::bgr24, 1, bgr),
               MjpegError);
  const auto jpeg = camera_jpeg();
  decoder.decode(jpeg.data(), jpeg.size(), PixelFormat::bgr24, 1, bgr);
  EXPECT_EQ(bgr.size(), cv::Size(640, 480));
}

TEST(MjpegDecoder, ATruncatedFrameDecodesWithAWarningOrThrows) {
  const auto jpeg = camera_jpeg();
  MjpegDecoder decoder;
  cv::Mat bgr;
  try {
    decoder.decode(jpeg.data(), jpeg.size() / 2, PixelFormat::bgr24, 1, bgr);
    EXPECT_GT(decoder.warnings(), 0u);
  } catch (const MjpegError&) {
    SUCCEED();
  }
}

TEST(MjpegDecoder, ScaledSizeRoundsUpAsLibjpegDoes) {
  EXPECT_EQ(mjpeg_scaled_size({640, 480}, 8), cv::Size(80, 60));
  EXPECT_EQ(mjpeg_scaled_size({642, 481}, 4), cv::Size(161, 121));
}

}  // namespace
}  // namespace handgrid::drivers
