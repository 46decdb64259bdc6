// Intrinsic calibration of OpenCV's own stereo sample photographs (Debian's opencv-doc).
#include "algorithms/calibration/intrinsic_session.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <string>

namespace handgrid::calibration {
namespace {

const char* const kSampleDir = "/usr/share/doc/opencv-doc/examples/data/";

cv::Mat sample(const std::string& name) {
  const cv::Mat image = cv::imread(kSampleDir + name, cv::IMREAD_GRAYSCALE);
  EXPECT_FALSE(image.empty()) << "opencv-doc sample " << name
                              << " missing (scripts/packages/tracker.txt lists opencv-doc)";
  return image;
}

std::string numbered(const char* side, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "%s%02d.jpg", side, index);
  return name;
}

TEST(CalibrationPhotos, LeftCameraMatchesOpenCvSample) {
  const BoardSpec board{9, 6, 0.025};
  IntrinsicSession session(board, {640, 480});
  for (int i = 1; i <= 14; ++i) {
    if (i == 10) continue;  // the sample set has no left10/right10
    const ViewOutcome outcome = session.offer(sample(numbered("left", i)), numbered("left", i));
    EXPECT_EQ(outcome.rejection, ViewRejection::none) << outcome.name;
  }
  const IntrinsicReport report = session.finish();
  ASSERT_TRUE(report.fit);
  // OpenCV's calibration sample reports 0.39 px and fx = fy = 535.9 for these views
  // (left_intrinsics.yml beside them, fitted with a fixed aspect ratio and k3).
  EXPECT_LT(report.fit->rms_px, 0.4);
  EXPECT_NEAR(report.fit->K(0, 0), 535.9, 0.01 * 535.9);
  EXPECT_NEAR(report.fit->K(1, 1), 535.9, 0.01 * 535.9);
  EXPECT_NEAR(report.fit->K(0, 2), 342.3, 5.0);
  EXPECT_NEAR(report.fit->K(1, 2), 235.6, 5.0);
}

}  // namespace
}  // namespace handgrid::calibration
