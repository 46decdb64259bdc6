// Skin segmentation and the per-cell occupancy likelihood.
#include "algorithms/tracker/occupancy_likelihood.hpp"
#include "algorithms/tracker/scale_space.hpp"
#include "algorithms/tracker/skin_model.hpp"

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <random>

namespace handgrid::tracker {
namespace {

constexpr float kThreshold = 0.4f;

cv::Mat solid_rgb(int r, int g, int b) { return cv::Mat(4, 4, CV_8UC3, cv::Scalar(b, g, r)); }

bool classified_skin(const SkinModel& model, int r, int g, int b) {
  return model.skin_mask(solid_rgb(r, g, b), kThreshold).at<std::uint8_t>(0, 0) == 255;
}

TEST(TrackerSkinModel, DefaultModelAcceptsLightToDarkSkin) {
  const SkinModel model = SkinModel::default_model();
  EXPECT_EQ(model.hue_bins(), 30);
  EXPECT_EQ(model.saturation_bins(), 32);
  const int tones[][3] = {{236, 204, 184}, {255, 219, 172}, {224, 172, 105}, {210, 160, 120},
                          {198, 134, 66},  {141, 85, 36},   {120, 75, 55},   {75, 50, 35}};
  for (const auto& rgb : tones) {
    EXPECT_TRUE(classified_skin(model, rgb[0], rgb[1], rgb[2]))
        << "RGB " << rgb[0] << "," << rgb[1] << "," << rgb[2];
  }
}

TEST(TrackerSkinModel, DefaultModelRejectsBackgrounds) {
  const SkinModel model = SkinModel::default_model();
  const int colours[][3] = {{245, 245, 220}, {225, 210, 180}, {128, 128, 128}, {250, 250, 250},
                            {40, 60, 200},   {50, 160, 60},   {12, 8, 6},      {95, 95, 95}};
  for (const auto& rgb : colours) {
    EXPECT_FALSE(classified_skin(model, rgb[0], rgb[1], rgb[2]))
        << "RGB " << rgb[0] << "," << rgb[1] << "," << rgb[2];
  }
}

TEST(TrackerSkinModel, BackProjectionIsFloatProbability) {
  const SkinModel model = SkinModel::default_model();
  const cv::Mat probability = model.back_project(solid_rgb(210, 160, 120));
  ASSERT_EQ(probability.type(), CV_32F);
  EXPECT_FLOAT_EQ(probability.at<float>(0, 0), 1.f);
  EXPECT_FLOAT_EQ(model.back_project(solid_rgb(128, 128, 128)).at<float>(0, 0), 0.f);
}

TEST(TrackerSkinModel, LearnReproducesSeparableColourSplit) {
  // Left third skin-labelled reddish, middle third unlabelled blue, right third a colour that is
  // labelled skin on half of its pixels.
  cv::Mat image(10, 30, CV_8UC3, cv::Scalar(0, 0, 0)), mask(10, 30, CV_8U, cv::Scalar(0));
  image(cv::Rect(0, 0, 10, 10)).setTo(cv::Scalar(90, 120, 200));
  mask(cv::Rect(0, 0, 10, 10)).setTo(255);
  image(cv::Rect(10, 0, 10, 10)).setTo(cv::Scalar(200, 90, 60));
  image(cv::Rect(20, 0, 10, 10)).setTo(cv::Scalar(60, 200, 90));
  mask(cv::Rect(20, 0, 10, 5)).setTo(255);
  const SkinModel model = SkinModel::learn({image}, {mask});
  const cv::Mat p = model.back_project(image);
  EXPECT_FLOAT_EQ(p.at<float>(5, 5), 1.f);
  EXPECT_FLOAT_EQ(p.at<float>(5, 15), 0.f);
  EXPECT_FLOAT_EQ(p.at<float>(5, 25), 0.5f);
  // A colour never seen in training has no evidence of skin.
  EXPECT_FLOAT_EQ(model.back_project(solid_rgb(250, 250, 250)).at<float>(0, 0), 0.f);
}

TEST(TrackerSkinModel, RejectsInconsistentInput) {
  EXPECT_THROW(SkinModel(30, 32, std::vector<float>(10)), std::invalid_argument);
  EXPECT_THROW(SkinModel::learn({cv::Mat(4, 4, CV_8UC3)}, {}), std::invalid_argument);
}

TEST(TrackerScaleSpace, LevelOneAveragesPixelBlocks) {
  cv::Mat image(4, 4, CV_8UC3, cv::Scalar(0, 0, 0));
  image(cv::Rect(0, 0, 2, 2)).setTo(cv::Scalar(100, 40, 200));
  image.at<cv::Vec3b>(2, 2) = cv::Vec3b(200, 200, 200);
  cv::Mat scaled;
  downsample(image, 1, scaled);
  ASSERT_EQ(scaled.size(), cv::Size(2, 2));
  EXPECT_EQ(scaled.at<cv::Vec3b>(0, 0), cv::Vec3b(100, 40, 200));
  EXPECT_EQ(scaled.at<cv::Vec3b>(1, 1), cv::Vec3b(50, 50, 50));
  EXPECT_EQ(scaled_size({641, 480}, 1), cv::Size(321, 240));
}

TEST(TrackerOccupancyLikelihood, IntegralRectangleSumsMatchBruteForce) {
  std::mt19937 random(7);
  cv::Mat mask(60, 80, CV_8U);
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) mask.at<std::uint8_t>(y, x) = (random() % 3 == 0) ? 255 : 0;
  }
  cv::Mat integral;
  cv::integral(mask, integral, CV_32S);
  for (int trial = 0; trial < 200; ++trial) {
    ScreenRectangle r;
    r.x0 = static_cast<int>(random() % 80);
    r.x1 = r.x0 + 1 + static_cast<int>(random() % (80 - r.x0));
    r.y0 = static_cast<int>(random() % 60);
    r.y1 = r.y0 + 1 + static_cast<int>(random() % (60 - r.y0));
    r.area_px = (r.x1 - r.x0) * (r.y1 - r.y0);
    int expected = 0;
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) expected += mask.at<std::uint8_t>(y, x) == 255;
    }
    ASSERT_EQ(skin_pixel_count(integral, r), expected);
  }
}

// Two identical downward cameras (see the grid geometry test): the single 0.1 m cell centred at
// (0.1, 0.1, 0.5) covers pixels x 366..486, y 74..194 (121 x 121) at level 0.
RigCalibration two_downward_cameras() {
  CameraCalibration camera;
  camera.K = cv::Matx33d(500, 0, 320, 0, 500, 240, 0, 0, 1);
  camera.R = cv::Matx33d(1, 0, 0, 0, -1, 0, 0, 0, -1);
  camera.t = cv::Vec3d(0, 0, 1);
  RigCalibration rig;
  rig.cameras = {camera, camera};
  return rig;
}

GridSpec single_cell() {
  GridSpec grid;
  grid.origin_m = {0.05, 0.05, 0.45};
  grid.size_m = cv::Vec3d::all(0.1);
  grid.step_m = 0.1;
  grid.hand_cube_m = 0.1;
  return grid;
}

TEST(TrackerOccupancyLikelihood, ProductOfSkinFractions) {
  const auto rectangles = ScreenRectangles::build(two_downward_cameras(), single_cell(), 0);
  cv::Mat full(480, 640, CV_8U, cv::Scalar(255)), half(480, 640, CV_8U, cv::Scalar(0));
  half(cv::Rect(366, 0, 60, 480)).setTo(255);  // 60 of the 121 columns
  OccupancyLikelihood occupancy;
  std::vector<float> likelihood;
  occupancy.compute(rectangles, {full, half}, likelihood);
  ASSERT_EQ(likelihood.size(), 1u);
  EXPECT_NEAR(likelihood[0], 60.0 / 121.0, 1e-6);
}

TEST(TrackerOccupancyLikelihood, CameraSeeingNothingGivesZero) {
  const auto rectangles = ScreenRectangles::build(two_downward_cameras(), single_cell(), 0);
  cv::Mat full(480, 640, CV_8U, cv::Scalar(255)), empty(480, 640, CV_8U, cv::Scalar(0));
  OccupancyLikelihood occupancy;
  std::vector<float> likelihood;
  occupancy.compute(rectangles, {full, empty}, likelihood);
  EXPECT_EQ(likelihood[0], 0.f);
}

TEST(TrackerOccupancyLikelihood, CellSeenByOneCameraNeedsItToBeEnough) {
  RigCalibration rig = two_downward_cameras();
  rig.cameras[1].t = cv::Vec3d(5.0, 0, 1);  // camera 1 shifted far away: the cell is off-image
  const auto rectangles = ScreenRectangles::build(rig, single_cell(), 0);
  ASSERT_TRUE(rectangles.at(0, 0).visible());
  ASSERT_FALSE(rectangles.at(1, 0).visible());
  cv::Mat full(480, 640, CV_8U, cv::Scalar(255));
  std::vector<float> likelihood;
  OccupancyLikelihood both_required(2);
  both_required.compute(rectangles, {full, full}, likelihood);
  EXPECT_EQ(likelihood[0], 0.f);
  OccupancyLikelihood one_enough(1);
  one_enough.compute(rectangles, {full, full}, likelihood);
  EXPECT_EQ(likelihood[0], 1.f);
}

}  // namespace
}  // namespace handgrid::tracker
