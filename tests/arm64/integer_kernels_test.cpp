// The tracker's integral rows and Q16 skin fractions held bit for bit to their portable
// definitions (NEON in the aarch64 build, under qemu-aarch64; natively the portable code), on
// every row length around the vector steps, on random values, and on skin masks of the simulated
// scene with the grid's real screen rectangles. The integral images also equal OpenCV's.
#include "algorithms/tracker/integer_kernels.hpp"
#include "algorithms/tracker/grid_spec.hpp"
#include "algorithms/tracker/screen_rectangles.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace handgrid::tracker {
namespace {

TEST(IntegerKernels, EachTargetRunsItsVariant) {
#if defined(__aarch64__)
  EXPECT_STREQ(integer_kernel_variant(), "neon");
#else
  EXPECT_STREQ(integer_kernel_variant(), "portable");
#endif
}

TEST(IntegerKernels, IntegralRowsOfEveryWidthEqualThePortableRows) {
  std::mt19937 rng(3);
  for (int width = 0; width <= 70; ++width) {
    std::vector<std::uint8_t> pixels(width);
    for (std::uint8_t& p : pixels) p = static_cast<std::uint8_t>(rng());
    // Whole 32-bit range above, so carries into the high bits and wrapping are exercised.
    std::vector<std::int32_t> above(width + 1);
    for (std::int32_t& a : above) a = static_cast<std::int32_t>(rng());
    std::vector<std::int32_t> ours(width + 1, 7), portable_row(width + 1, 9);
    integral_row(pixels.data(), width, above.data(), ours.data());
    portable::integral_row(pixels.data(), width, above.data(), portable_row.data());
    EXPECT_EQ(ours, portable_row) << "width " << width << ", " << integer_kernel_variant();
  }
  // All 255: the largest prefix sums within a vector step.
  std::vector<std::uint8_t> saturated(64, 255);
  std::vector<std::int32_t> zero(65, 0), ours(65), portable_row(65);
  integral_row(saturated.data(), 64, zero.data(), ours.data());
  portable::integral_row(saturated.data(), 64, zero.data(), portable_row.data());
  EXPECT_EQ(ours, portable_row);
  EXPECT_EQ(ours[64], 64 * 255);
}

// A 0/255 skin mask of the simulated scene at scale level 1, as the tracker's masks are.
cv::Mat simulated_mask(const CameraCalibration& camera) {
  const cv::Mat frame =
      test::render_cubes(camera, {640, 480}, {{0.55, 0.10, 0.12}, {0.85, 0.3, 0.2}}, 0.06);
  cv::Mat half, mask;
  cv::resize(frame, half, {320, 240}, 0, 0, cv::INTER_AREA);
  cv::inRange(half, test::kSkinBgr - cv::Vec3b(12, 12, 12), test::kSkinBgr + cv::Vec3b(12, 12, 12),
              mask);
  return mask;
}

TEST(IntegerKernels, IntegralImagesEqualOpenCVs) {
  std::mt19937 rng(21);
  std::vector<cv::Mat> images;
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(17, 3), cv::Size(320, 240)}) {
    cv::Mat random(size, CV_8U);
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) random.at<std::uint8_t>(y, x) = rng() & 0xFF;
    }
    images.push_back(random);
  }
  for (const CameraCalibration& camera : test::front_and_side_rig().cameras) {
    images.push_back(simulated_mask(camera));
    ASSERT_GT(cv::countNonZero(images.back()), 100);
  }
  // Empty rows above, below and inside the skin rows, which integral_u8 fills or copies instead
  // of summing: an empty mask, skin in the first or the last row only, and a band with gaps.
  images.push_back(cv::Mat::zeros(240, 320, CV_8U));
  for (const std::vector<int>& skin_rows :
       {std::vector<int>{0}, {239}, {0, 239}, {57, 58, 61, 90}, {1, 120, 238}}) {
    cv::Mat banded = cv::Mat::zeros(240, 320, CV_8U);
    for (const int y : skin_rows) {
      for (int x = 0; x < 320; ++x) banded.at<std::uint8_t>(y, x) = (rng() % 3 == 0) ? 255 : 0;
      banded.at<std::uint8_t>(y, static_cast<int>(rng() % 320)) = 255;
    }
    images.push_back(banded);
  }
  for (const cv::Mat& image : images) {
    cv::Mat ours, opencv;
    integral_u8(image, ours);
    cv::integral(image, opencv, CV_32S);
    ASSERT_EQ(ours.size(), opencv.size());
    EXPECT_EQ(cv::countNonZero(ours != opencv), 0) << image.size();
  }
}

void expect_fractions_equal(const cv::Mat& integral, const std::vector<RectangleCorners>& corners,
                            const std::vector<std::uint64_t>& reciprocals,
                            const std::string& what) {
  const int count = static_cast<int>(corners.size());
  std::vector<std::uint32_t> ours(count, 7), portable_fractions(count, 9);
  skin_fractions_q16(integral.ptr<std::int32_t>(), corners.data(), reciprocals.data(), count,
                     ours.data());
  portable::skin_fractions_q16(integral.ptr<std::int32_t>(), corners.data(), reciprocals.data(),
                               count, portable_fractions.data());
  EXPECT_EQ(ours, portable_fractions) << what << ", " << integer_kernel_variant();
}

TEST(IntegerKernels, SkinFractionsOfRandomRectanglesEqualThePortableOnes) {
  std::mt19937 rng(8);
  cv::Mat mask(60, 80, CV_8U);
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) mask.at<std::uint8_t>(y, x) = (rng() & 1) ? 255 : 0;
  }
  cv::Mat integral;
  integral_u8(mask, integral);
  for (int count = 0; count <= 13; ++count) {
    std::vector<RectangleCorners> corners;
    std::vector<std::uint64_t> reciprocals;
    for (int i = 0; i < count; ++i) {
      const int x0 = static_cast<int>(rng() % mask.cols), y0 = static_cast<int>(rng() % mask.rows);
      const int x1 = x0 + 1 + static_cast<int>(rng() % (mask.cols - x0));
      const int y1 = y0 + 1 + static_cast<int>(rng() % (mask.rows - y0));
      corners.push_back(rectangle_corners(x0, y0, x1, y1, integral.cols));
      // Every third reciprocal arbitrary (high half set, fractions above one clamped), the rest
      // as the tracker forms them, 2^40 / (255 * area).
      const std::uint64_t area = static_cast<std::uint64_t>(x1 - x0) * (y1 - y0);
      reciprocals.push_back(i % 3 == 2
                                ? (std::uint64_t{rng()} << 12 | rng())
                                : ((std::uint64_t{1} << 40) + 255 * area / 2) / (255 * area));
    }
    expect_fractions_equal(integral, corners, reciprocals, "count " + std::to_string(count));
  }
  // One-pixel rectangles have the one reciprocal above 2^32; an all-skin one is exactly 1.
  cv::Mat skin(4, 4, CV_8U, cv::Scalar(255)), skin_integral;
  integral_u8(skin, skin_integral);
  const std::uint64_t one_pixel = ((std::uint64_t{1} << 40) + 127) / 255;
  ASSERT_GT(one_pixel, std::uint64_t{1} << 32);
  const std::vector<RectangleCorners> pixels(5, rectangle_corners(1, 1, 2, 2, skin_integral.cols));
  expect_fractions_equal(skin_integral, pixels, std::vector<std::uint64_t>(5, one_pixel),
                         "one-pixel rectangles");
  std::vector<std::uint32_t> fractions(5);
  skin_fractions_q16(skin_integral.ptr<std::int32_t>(), pixels.data(),
                     std::vector<std::uint64_t>(5, one_pixel).data(), 5, fractions.data());
  EXPECT_EQ(fractions, std::vector<std::uint32_t>(5, 1u << 16));
}

TEST(IntegerKernels, SkinFractionsOfTheGridOnSimulatedMasksEqualThePortableOnes) {
  const RigCalibration rig = test::front_and_side_rig();
  const ScreenRectangles rectangles = ScreenRectangles::build(rig, GridSpec{}, 1);
  const int cols = rectangles.image_size_px().width + 1;
  int skin_cells = 0;
  for (int c = 0; c < rectangles.camera_count(); ++c) {
    cv::Mat integral;
    integral_u8(simulated_mask(rig.cameras[c]), integral);
    std::vector<RectangleCorners> corners;
    std::vector<std::uint64_t> reciprocals;
    for (int cell = 0; cell < rectangles.cell_count(); ++cell) {
      const ScreenRectangle& r = rectangles.at(c, cell);
      if (!r.visible()) continue;
      corners.push_back(rectangle_corners(r.x0, r.y0, r.x1, r.y1, cols));
      const std::uint64_t denominator = 255u * static_cast<std::uint64_t>(r.area_px);
      reciprocals.push_back(((std::uint64_t{1} << 40) + denominator / 2) / denominator);
    }
    ASSERT_GT(corners.size(), 100u);
    expect_fractions_equal(integral, corners, reciprocals, "camera " + std::to_string(c));
    std::vector<std::uint32_t> fractions(corners.size());
    skin_fractions_q16(integral.ptr<std::int32_t>(), corners.data(), reciprocals.data(),
                       static_cast<int>(corners.size()), fractions.data());
    for (const std::uint32_t f : fractions) skin_cells += f > 0;
  }
  // The comparison covered cells with skin, not only empty ones.
  EXPECT_GT(skin_cells, 20);
}

}  // namespace
}  // namespace handgrid::tracker
