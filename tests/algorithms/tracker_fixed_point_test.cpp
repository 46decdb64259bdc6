// The integer path against the float reference: identical scale space and masks, and Q16 cell
// likelihoods within the stated tolerance.
#include "algorithms/tracker/integer_kernels.hpp"
#include "algorithms/tracker/occupancy_likelihood.hpp"
#include "algorithms/tracker/occupancy_likelihood_q16.hpp"
#include "algorithms/tracker/scale_space.hpp"
#include "algorithms/tracker/skin_lookup.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace handgrid::tracker {
namespace {

cv::Mat noisy_scene(const CameraCalibration& camera) {
  cv::Mat image =
      test::render_cubes(camera, {640, 480}, {{0.62, 0.04, 0.07}, {1.08, 0.21, 0.14}}, 0.05);
  cv::Mat noise(image.size(), CV_8UC3);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 24);
  cv::add(image, noise, image);
  return image;
}

TEST(FixedPoint, HalvingEqualsAreaResize) {
  const cv::Mat image = noisy_scene(test::front_and_side_rig().cameras[0]);
  cv::Mat ours, opencv;
  halve_bgr(image, ours);
  cv::resize(image, opencv, {320, 240}, 0.0, 0.0, cv::INTER_AREA);
  EXPECT_EQ(cv::norm(ours, opencv, cv::NORM_INF), 0.0);
}

TEST(FixedPoint, HalvingRoundsHalfUp) {
  // 2x2 blocks summing to 4k + 2 average to k + 0.5, which rounds up.
  cv::Mat image(2, 2, CV_8UC3, cv::Scalar(10, 10, 10));
  image.at<cv::Vec3b>(0, 0) = cv::Vec3b(12, 11, 10);
  cv::Mat half;
  halve_bgr(image, half);
  EXPECT_EQ(half.at<cv::Vec3b>(0, 0), cv::Vec3b(11, 10, 10));  // 42/4, 41/4, 40/4
}

TEST(FixedPoint, LookupMaskEqualsHsvHistogramMask) {
  const SkinModel model = SkinModel::default_model();
  const SkinLookup lookup(model, 0.4f);
  for (const CameraCalibration& camera : test::front_and_side_rig().cameras) {
    const cv::Mat image = noisy_scene(camera);
    cv::Mat ours;
    lookup.mask_bgr(image, ours);
    EXPECT_EQ(cv::countNonZero(ours != model.skin_mask(image, 0.4f)), 0);
    EXPECT_GT(cv::countNonZero(ours), 0);
  }
}

TEST(FixedPoint, HalfSkinInBothCamerasIsAQuarterInQ16) {
  // A rectangle half skin is 0.5 = 32768 in Q16; two cameras each seeing half skin give
  // 0.25 = 16384.
  const RigCalibration rig = test::front_and_side_rig();
  const ScreenRectangles rectangles = ScreenRectangles::build(rig, GridSpec{}, 1);
  std::vector<cv::Mat> masks(2, cv::Mat(rectangles.image_size_px(), CV_8U, cv::Scalar(0)));
  masks[0] = masks[0].clone();
  masks[1] = masks[1].clone();
  // A cell whose rectangles have even widths in both views, so half the columns are half the
  // area.
  int cell = 0;
  auto even = [&](int c, int n) {
    const ScreenRectangle& r = rectangles.at(c, n);
    return r.visible() && (r.x1 - r.x0) % 2 == 0;
  };
  while (cell < rectangles.cell_count() && !(even(0, cell) && even(1, cell))) ++cell;
  ASSERT_LT(cell, rectangles.cell_count());
  for (int c = 0; c < 2; ++c) {
    const ScreenRectangle& r = rectangles.at(c, cell);
    masks[c](cv::Rect(r.x0, r.y0, (r.x1 - r.x0) / 2, r.y1 - r.y0)).setTo(255);
  }
  OccupancyLikelihoodQ16 occupancy(2);
  std::vector<LikelihoodQ16> likelihood;
  occupancy.compute(rectangles, masks, likelihood);
  EXPECT_EQ(likelihood[cell], 16384u);
}

TEST(FixedPoint, Q16LikelihoodsWithinTwoUlpOfTheFloatReference) {
  const RigCalibration rig = test::front_and_side_rig();
  const ScreenRectangles rectangles = ScreenRectangles::build(rig, GridSpec{}, 1);
  const SkinModel model = SkinModel::default_model();
  std::vector<cv::Mat> masks;
  for (const CameraCalibration& camera : rig.cameras) {
    cv::Mat half;
    halve_bgr(noisy_scene(camera), half);
    masks.push_back(model.skin_mask(half, 0.4f));
  }
  OccupancyLikelihood reference(2);
  OccupancyLikelihoodQ16 fixed(2);
  std::vector<float> expected;
  std::vector<LikelihoodQ16> actual;
  reference.compute(rectangles, masks, expected);
  fixed.compute(rectangles, masks, actual);
  ASSERT_EQ(actual.size(), expected.size());
  // Truncating each of two Q16 fractions and rounding their product: under 2 * 2^-16 + 2^-17.
  const double tolerance = 2.5 / kOneQ16;
  int nonzero = 0;
  for (std::size_t cell = 0; cell < actual.size(); ++cell) {
    EXPECT_NEAR(static_cast<double>(actual[cell]) / kOneQ16, expected[cell], tolerance)
        << "cell " << cell;
    nonzero += expected[cell] > 0.1f;
  }
  EXPECT_GT(nonzero, 0);
}

}  // namespace
}  // namespace handgrid::tracker
