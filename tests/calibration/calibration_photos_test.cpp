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

TEST(CalibrationPhotos, LeftCameraReachesSubPixelRms) {
  const BoardSpec board{9, 6, 0.025};
  IntrinsicSession session(board, {640, 480});
  for (int i = 1; i <= 14; ++i) {
    if (i == 10) continue;  // the sample set has no left10/right10
    const ViewOutcome outcome = session.offer(sample(numbered("left", i)), numbered("left", i));
    std::printf("%s %s edge %.2f\n", outcome.name.c_str(), view_rejection_text(outcome.rejection),
                outcome.edge_width_px);
  }
  const IntrinsicReport report = session.finish();
  ASSERT_TRUE(report.fit);
  std::printf("rms %.3f fx %.1f fy %.1f cx %.1f cy %.1f\n", report.fit->rms_px, report.fit->K(0, 0),
              report.fit->K(1, 1), report.fit->K(0, 2), report.fit->K(1, 2));
  for (auto& r : report.verdict.reasons) std::printf("%s\n", r.c_str());
  EXPECT_LT(report.fit->rms_px, 0.5);
}

}  // namespace
}  // namespace handgrid::calibration
