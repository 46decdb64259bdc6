// The default skin model on real photographs of hands (Debian's opencv-doc tutorial images, see
// scripts/packages/tracker.txt) against hand masks made for them (tests/data/skin, made by a
// per-photo red-minus-green threshold, the largest region with its holes filled, checked by eye).
#include "algorithms/tracker/skin_model.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <string>

namespace handgrid::tracker {
namespace {

const std::filesystem::path kPhotos = "/usr/share/doc/opencv-doc/opencv4/html";
const std::filesystem::path kMasks = std::filesystem::path(HANDGRID_SOURCE_DIR) / "tests/data/skin";

double intersection_over_union(const cv::Mat& a, const cv::Mat& b) {
  const double both = cv::countNonZero(a & b);
  const double either = cv::countNonZero(a | b);
  return either > 0 ? both / either : 0.0;
}

class SkinOnPhotographs : public ::testing::TestWithParam<std::string> {};

TEST_P(SkinOnPhotographs, MaskOverlapsTheHandByThreeQuarters) {
  const std::filesystem::path photo = kPhotos / (GetParam() + ".jpg");
  const cv::Mat bgr = cv::imread(photo.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(bgr.empty()) << photo << " is missing: install opencv-doc (scripts/install-deps.sh)";
  const cv::Mat truth =
      cv::imread((kMasks / (GetParam() + ".mask.png")).string(), cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(truth.size(), bgr.size());
  const cv::Mat mask = SkinModel::default_model().skin_mask(bgr, 0.4f);
  EXPECT_GE(intersection_over_union(mask, truth), 0.75);
}

INSTANTIATE_TEST_SUITE_P(OpencvDoc, SkinOnPhotographs,
                         ::testing::Values("handSrc", "handDst", "Back_Projection_Theory0",
                                           "Histogram_Comparison_Source_1",
                                           "Histogram_Comparison_Source_2"));

}  // namespace
}  // namespace handgrid::tracker
