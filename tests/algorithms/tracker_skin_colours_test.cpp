// The default skin model on single colours read off rendered frames: a maroon shirt (seeds 7
// and 203 of the simulator) must not be skin, the hands next to it must.
#include "algorithms/tracker/skin_model.hpp"

#include <gtest/gtest.h>

namespace handgrid::tracker {
namespace {

bool is_skin(const cv::Vec3b& bgr) {
  const cv::Mat pixel(1, 1, CV_8UC3, cv::Scalar(bgr[0], bgr[1], bgr[2]));
  return SkinModel::default_model().skin_mask(pixel, 0.4f).at<std::uint8_t>(0, 0) == 255;
}

TEST(SkinColours, MaroonShirtIsNotSkin) {
  EXPECT_FALSE(is_skin({28, 22, 77}));  // HSV 177, 182, 77
  EXPECT_FALSE(is_skin({30, 24, 79}));
}

TEST(SkinColours, HandsBesideTheShirtAreSkin) {
  EXPECT_TRUE(is_skin({117, 152, 196}));  // medium tone, HSV 13, 103, 196
  EXPECT_TRUE(is_skin({50, 62, 80}));     // darkest tone in shade, HSV 12, 96, 80
}

}  // namespace
}  // namespace handgrid::tracker
