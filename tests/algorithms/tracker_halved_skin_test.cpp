// The fused halving and colour-cell lookup (HalvedSkinLookup) against its scalar definition and
// against the float reference of the same steps: cv::resize INTER_AREA then the HSV histogram
// mask, with YUV pictures first converted by OpenCV.
#include "algorithms/tracker/halved_skin_lookup.hpp"
#include "algorithms/tracker/halved_skin_rows.hpp"
#include "algorithms/tracker/occupancy_likelihood.hpp"
#include "algorithms/tracker/occupancy_likelihood_q16.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <random>

namespace handgrid::tracker {
namespace {

// Rendered hands, desk and wall with sensor noise, blurred so that edges mix the colours.
cv::Mat noisy_scene(const CameraCalibration& camera) {
  cv::Mat image =
      test::render_cubes(camera, {640, 480}, {{0.62, 0.04, 0.07}, {1.08, 0.21, 0.14}}, 0.05);
  cv::GaussianBlur(image, image, {5, 5}, 1.5);
  cv::Mat noise(image.size(), CV_8UC3);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 24);
  cv::add(image, noise, image);
  return image;
}

// OpenCV's I420 of a BGR picture, and the YUYV with the same samples (each chroma row twice).
cv::Mat to_i420(const cv::Mat& bgr) {
  cv::Mat i420;
  cv::cvtColor(bgr, i420, cv::COLOR_BGR2YUV_I420);
  return i420;
}
cv::Mat to_yuyv(const cv::Mat& i420) {
  const int w = i420.cols, h = i420.rows * 2 / 3;
  const std::uint8_t* luma = i420.ptr<std::uint8_t>(0);
  const std::uint8_t* u = luma + w * h;
  const std::uint8_t* v = u + w * h / 4;
  cv::Mat yuyv(h, w, CV_8UC2);
  for (int y = 0; y < h; ++y) {
    std::uint8_t* out = yuyv.ptr<std::uint8_t>(y);
    for (int x = 0; x < w / 2; ++x) {
      out[4 * x] = luma[y * w + 2 * x];
      out[4 * x + 1] = u[(y / 2) * (w / 2) + x];
      out[4 * x + 2] = luma[y * w + 2 * x + 1];
      out[4 * x + 3] = v[(y / 2) * (w / 2) + x];
    }
  }
  return yuyv;
}

// The float reference: BGR picture, area resize to half, HSV histogram mask.
cv::Mat reference_mask(const cv::Mat& bgr) {
  cv::Mat half;
  cv::resize(bgr, half, {bgr.cols / 2, bgr.rows / 2}, 0.0, 0.0, cv::INTER_AREA);
  return SkinModel::default_model().skin_mask(half, 0.4f);
}

const HalvedSkinLookup& lookup() {
  static const SkinLookup colours(SkinModel::default_model(), 0.4f);
  static const HalvedSkinLookup halved(colours);
  return halved;
}

TEST(HalvedSkin, ScalarRowOfOneBlockIsTheBitOfItsRoundedMeans) {
  // Blue 10, 11, 12, 14: rounded means of the rows 11 and 13, then 12; green 40..43 gives 41 and
  // 43, then 42; red 200 everywhere. Colour (12, 42, 200): brick 3 | 10 << 6 | 50 << 12, bit
  // 0 | 2 << 2 | 0 << 4 = 8.
  const std::uint8_t top[6] = {10, 40, 200, 11, 42, 200};
  const std::uint8_t bottom[6] = {12, 41, 200, 14, 43, 200};
  std::vector<std::uint64_t> bricks(kColourBrickCount, 0);
  const SkinCells table{bricks.data()};
  std::uint8_t mask = 1;
  bricks[3 | (10 << 6) | (50 << 12)] = ~(std::uint64_t{1} << 8);  // every other colour is skin
  scalar::skin_row_bgr(top, bottom, 1, table, &mask);
  EXPECT_EQ(mask, 0);
  bricks[3 | (10 << 6) | (50 << 12)] = std::uint64_t{1} << 8;
  scalar::skin_row_bgr(top, bottom, 1, table, &mask);
  EXPECT_EQ(mask, 255);
}

TEST(HalvedSkin, VectorRowsEqualTheScalarDefinition) {
  std::mt19937 rng(3);
  // Random bits, and a third of the bricks all skin or all not (a model's inside and outside).
  std::vector<std::uint64_t> bricks(kColourBrickCount);
  for (std::uint64_t& word : bricks) {
    const unsigned kind = rng() % 3;
    word = kind == 0 ? 0 : (kind == 1 ? ~std::uint64_t{0} : (std::uint64_t{rng()} << 32) | rng());
  }
  const SkinCells table{bricks.data()};
  for (const int width : {1, 7, 8, 9, 16, 17, 24, 31, 32, 33, 37, 64, 65, 320}) {
    std::vector<std::uint8_t> top(6 * width), bottom(6 * width), u(width), v(width);
    for (auto* row : {&top, &bottom, &u, &v}) {
      for (std::uint8_t& byte : *row) byte = static_cast<std::uint8_t>(rng());
    }
    std::vector<std::uint8_t> vector(width), scalar_mask(width);
    skin_row_bgr(top.data(), bottom.data(), width, table, vector.data());
    scalar::skin_row_bgr(top.data(), bottom.data(), width, table, scalar_mask.data());
    EXPECT_EQ(vector, scalar_mask) << "BGR, width " << width << ", " << skin_row_variant();
#if defined(__x86_64__)
    if (ssse3::available()) {
      ssse3::skin_row_bgr(top.data(), bottom.data(), width, table, vector.data());
      EXPECT_EQ(vector, scalar_mask) << "BGR, width " << width << ", ssse3";
    }
#endif
#if defined(__x86_64__)
    if (avx2::available()) {
      avx2::skin_row_bgr(top.data(), bottom.data(), width, table, vector.data());
      EXPECT_EQ(vector, scalar_mask) << "BGR, width " << width << ", avx2";
    }
    if (avx512::available()) {
      avx512::skin_row_bgr(top.data(), bottom.data(), width, table, vector.data());
      EXPECT_EQ(vector, scalar_mask) << "BGR, width " << width << ", avx512";
    }
#endif
    skin_row_yuyv(top.data(), bottom.data(), width, table, vector.data());
    scalar::skin_row_yuyv(top.data(), bottom.data(), width, table, scalar_mask.data());
    EXPECT_EQ(vector, scalar_mask) << "YUYV, width " << width << ", " << skin_row_variant();
#if defined(__x86_64__)
    if (avx2::available()) {
      avx2::skin_row_yuyv(top.data(), bottom.data(), width, table, vector.data());
      EXPECT_EQ(vector, scalar_mask) << "YUYV, width " << width << ", avx2";
    }
#endif
    skin_row_i420(top.data(), bottom.data(), u.data(), v.data(), width, table, vector.data());
    scalar::skin_row_i420(top.data(), bottom.data(), u.data(), v.data(), width, table,
                          scalar_mask.data());
    EXPECT_EQ(vector, scalar_mask) << "I420, width " << width << ", " << skin_row_variant();
#if defined(__x86_64__)
    if (avx2::available()) {
      avx2::skin_row_i420(top.data(), bottom.data(), u.data(), v.data(), width, table,
                          vector.data());
      EXPECT_EQ(vector, scalar_mask) << "I420, width " << width << ", avx2";
      // Without halving: `width` pixels of YUYV (even widths) and of I420.
      const int even = width & ~1;
      std::vector<std::uint8_t> whole(even), scalar_whole(even);
      avx2::skin_row_yuyv_unhalved(top.data(), even, table, whole.data());
      scalar::skin_row_yuyv_unhalved(top.data(), even, table, scalar_whole.data());
      EXPECT_EQ(whole, scalar_whole) << "YUYV unhalved, width " << even << ", avx2";
      avx2::skin_row_i420_unhalved(top.data(), u.data(), v.data(), width, table, vector.data());
      scalar::skin_row_i420_unhalved(top.data(), u.data(), v.data(), width, table,
                                     scalar_mask.data());
      EXPECT_EQ(vector, scalar_mask) << "I420 unhalved, width " << width << ", avx2";
    }
#endif
  }
}

// The vector rows this CPU can run, each format's baseline first.
struct Rows {
  const char* name;
  decltype(&skin_row_bgr) bgr;
  decltype(&skin_row_yuyv) yuyv;
  decltype(&skin_row_i420) i420;
};
std::vector<Rows> vector_rows() {
  std::vector<Rows> rows{{skin_row_variant(), skin_row_bgr, skin_row_yuyv, skin_row_i420}};
#if defined(__x86_64__)
  if (avx2::available()) {
    rows.push_back({"avx2", avx2::skin_row_bgr, avx2::skin_row_yuyv, avx2::skin_row_i420});
  }
  if (avx512::available()) {
    rows.push_back(
        {"avx512 (BGR)", avx512::skin_row_bgr, avx2::skin_row_yuyv, avx2::skin_row_i420});
  }
#endif
  return rows;
}

// Thirty-two output pixels (one AVX-512 BGR step, two AVX2 steps, four SSE2 steps) against
// hand-computed decisions: each pixel has one of two colours, in an irregular pattern, and only
// one of them is skin.
TEST(HalvedSkin, VectorRowsDecideEachPixelOfAStep) {
  constexpr int kPixels = 32;
  // Pixels 0 4 5 6 10 11 13, 17 18 19 25 27 28 31.
  const auto second_colour = [](int j) { return (0x9A0E2C71u >> j) & 1u; };
  std::vector<std::uint64_t> bgr_bricks(kColourBrickCount, 0), yuv_bricks(kColourBrickCount, 0);
  // BGR: output pixel j's four inputs are all (12 or 13, 42, 200), so its mean is that colour:
  // (12, 42, 200) is brick 3 | 10 << 6 | 50 << 12, bit 0 | 2 << 2 = 8; (13, 42, 200) bit 9.
  bgr_bricks[3 | (10 << 6) | (50 << 12)] = std::uint64_t{1} << 8;
  // YUV: Y 100 or 101 (the mean of four equal samples), U 90, V 160: (100, 90, 160) is brick
  // 25 | 22 << 6 | 40 << 12, bit 0 | 2 << 2 | 0 << 4 = 8; (101, 90, 160) bit 9 of the same word.
  yuv_bricks[25 | (22 << 6) | (40 << 12)] = std::uint64_t{1} << 9;
  const SkinCells bgr_table{bgr_bricks.data()}, yuv_table{yuv_bricks.data()};
  std::vector<std::uint8_t> bgr(6 * kPixels), y_plane(2 * kPixels), u(kPixels, 90), v(kPixels, 160),
      yuyv(4 * kPixels);
  for (int i = 0; i < 2 * kPixels; ++i) {
    bgr[3 * i] = static_cast<std::uint8_t>(12 + second_colour(i / 2));
    bgr[3 * i + 1] = 42;
    bgr[3 * i + 2] = 200;
    y_plane[i] = static_cast<std::uint8_t>(100 + second_colour(i / 2));
  }
  for (int j = 0; j < kPixels; ++j) {
    yuyv[4 * j] = yuyv[4 * j + 2] = static_cast<std::uint8_t>(100 + second_colour(j));
    yuyv[4 * j + 1] = 90;
    yuyv[4 * j + 3] = 160;
  }
  for (const Rows& rows : vector_rows()) {
    std::vector<std::uint8_t> mask(kPixels, 7);
    rows.bgr(bgr.data(), bgr.data(), kPixels, bgr_table, mask.data());
    for (int j = 0; j < kPixels; ++j)
      EXPECT_EQ(mask[j], second_colour(j) ? 0 : 255) << rows.name << " BGR " << j;
    rows.i420(y_plane.data(), y_plane.data(), u.data(), v.data(), kPixels, yuv_table, mask.data());
    for (int j = 0; j < kPixels; ++j)
      EXPECT_EQ(mask[j], second_colour(j) ? 255 : 0) << rows.name << " I420 " << j;
    rows.yuyv(yuyv.data(), yuyv.data(), kPixels, yuv_table, mask.data());
    for (int j = 0; j < kPixels; ++j)
      EXPECT_EQ(mask[j], second_colour(j) ? 255 : 0) << rows.name << " YUYV " << j;
  }
}

// The rows without halving, sixteen pixels against hand-computed decisions: pixel j has Y 100 or
// 101 (irregular pattern), U 90 and V 160, of which only (101, 90, 160) is skin (brick
// 25 | 22 << 6 | 40 << 12, bit 9).
TEST(HalvedSkin, UnhalvedRowsDecideEachPixel) {
  const auto second_colour = [](int j) { return (0x2C71u >> j) & 1u; };
  std::vector<std::uint64_t> bricks(kColourBrickCount, 0);
  bricks[25 | (22 << 6) | (40 << 12)] = std::uint64_t{1} << 9;
  const SkinCells table{bricks.data()};
  std::vector<std::uint8_t> y(16), u(8, 90), v(8, 160), yuyv(32);
  for (int j = 0; j < 16; ++j) {
    y[j] = static_cast<std::uint8_t>(100 + second_colour(j));
    yuyv[2 * j] = y[j];
    yuyv[2 * j + 1] = j % 2 == 0 ? 90 : 160;
  }
  using YuyvRow = decltype(&scalar::skin_row_yuyv_unhalved);
  using I420Row = decltype(&scalar::skin_row_i420_unhalved);
  std::vector<std::pair<YuyvRow, I420Row>> rows{
      {scalar::skin_row_yuyv_unhalved, scalar::skin_row_i420_unhalved}};
#if defined(__x86_64__)
  if (avx2::available()) {
    rows.emplace_back(avx2::skin_row_yuyv_unhalved, avx2::skin_row_i420_unhalved);
  }
#endif
  for (std::size_t k = 0; k < rows.size(); ++k) {
    std::vector<std::uint8_t> mask(16, 7);
    rows[k].first(yuyv.data(), 16, table, mask.data());
    for (int j = 0; j < 16; ++j) {
      EXPECT_EQ(mask[j], second_colour(j) ? 255 : 0) << "variant " << k << ", YUYV " << j;
    }
    rows[k].second(y.data(), u.data(), v.data(), 16, table, mask.data());
    for (int j = 0; j < 16; ++j) {
      EXPECT_EQ(mask[j], second_colour(j) ? 255 : 0) << "variant " << k << ", I420 " << j;
    }
  }
}

// A table whose skin colours all pass the red-chroma gate lets the vector BGR rows skip blocks
// that fail it; the rows must still equal the scalar definition, which never looks at the gate.
TEST(HalvedSkin, GatedBgrRowsEqualTheScalarDefinition) {
  std::mt19937 rng(5);
  std::vector<std::uint64_t> bricks(kColourBrickCount);
  for (std::uint64_t& word : bricks) word = (std::uint64_t{rng()} << 32) | rng();
  for (int b = 0; b < 256; ++b) {
    for (int g = 0; g < 256; ++g) {
      for (int r = 0; r < 256; ++r) {
        const auto b8 = static_cast<std::uint8_t>(b), g8 = static_cast<std::uint8_t>(g),
                   r8 = static_cast<std::uint8_t>(r);
        if (!red_chroma_gate(b8, g8, r8)) {
          bricks[colour_brick(b8, g8, r8)] &= ~(std::uint64_t{1} << brick_bit(b8, g8, r8));
        }
      }
    }
  }
  const SkinCells gated{bricks.data(), true};
  for (const int width : {8, 9, 37, 65, 320}) {
    std::vector<std::uint8_t> top(6 * width), bottom(6 * width);
    // Blocks of 16 input pixels alternate between reddish (most pass) and random (most fail).
    for (auto* row : {&top, &bottom}) {
      for (int i = 0; i < 2 * width; ++i) {
        std::uint8_t* p = row->data() + 3 * i;
        for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(rng());
        if ((i / 16) % 2 == 0) p[2] = static_cast<std::uint8_t>(std::max(p[0], p[1]) | 0xC0);
      }
    }
    std::vector<std::uint8_t> vector(width), scalar_mask(width);
    scalar::skin_row_bgr(top.data(), bottom.data(), width, gated, scalar_mask.data());
    ASSERT_GT(std::count(scalar_mask.begin(), scalar_mask.end(), 255), 0) << width;
    skin_row_bgr(top.data(), bottom.data(), width, gated, vector.data());
    EXPECT_EQ(vector, scalar_mask) << "BGR, width " << width << ", " << skin_row_variant();
#if defined(__x86_64__)
    if (ssse3::available()) {
      ssse3::skin_row_bgr(top.data(), bottom.data(), width, gated, vector.data());
      EXPECT_EQ(vector, scalar_mask) << "BGR, width " << width << ", ssse3";
    }
    if (avx2::available()) {
      avx2::skin_row_bgr(top.data(), bottom.data(), width, gated, vector.data());
      EXPECT_EQ(vector, scalar_mask) << "BGR, width " << width << ", avx2";
    }
    if (avx512::available()) {
      avx512::skin_row_bgr(top.data(), bottom.data(), width, gated, vector.data());
      EXPECT_EQ(vector, scalar_mask) << "BGR, width " << width << ", avx512";
    }
#endif
  }
}

// A model that calls grey skin breaks the gate's premise: the lookup must not use it.
TEST(HalvedSkin, ModelOutsideTheGateIsNotGated) {
  const SkinModel everything(1, 1, {1.f});
  const SkinLookup colours(everything, 0.5f);
  const HalvedSkinLookup halved(colours);
  const cv::Mat grey(8, 32, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::Mat mask;
  halved.mask_half(grey, ImageFormat::bgr, mask);
  EXPECT_EQ(cv::countNonZero(mask), 4 * 16);
}

// Fraction of mask pixels where the fused lookup and the float reference disagree.
double disagreement(const cv::Mat& ours, const cv::Mat& reference) {
  EXPECT_EQ(ours.size(), reference.size());
  return static_cast<double>(cv::countNonZero(ours != reference)) /
         static_cast<double>(reference.total());
}

// A picture at the scale level already (mask_yuv): the same decision as OpenCV's conversion to
// BGR followed by the HSV histogram mask, pixel by pixel.
TEST(HalvedSkin, UnhalvedYuvAgreesWithTheFloatReference) {
  const CameraCalibration& camera = test::front_and_side_rig().cameras[0];
  cv::Mat half;
  cv::resize(noisy_scene(camera), half, {320, 240}, 0.0, 0.0, cv::INTER_AREA);
  const cv::Mat i420 = to_i420(half), yuyv = to_yuyv(i420);
  cv::Mat ours, bgr_of_i420, bgr_of_yuyv;
  cv::cvtColor(i420, bgr_of_i420, cv::COLOR_YUV2BGR_I420);
  cv::cvtColor(yuyv, bgr_of_yuyv, cv::COLOR_YUV2BGR_YUYV);
  const cv::Mat reference_i420 = SkinModel::default_model().skin_mask(bgr_of_i420, 0.4f);
  ASSERT_GT(cv::countNonZero(reference_i420), 200);
  lookup().mask_yuv(i420, ImageFormat::i420, ours);
  EXPECT_LT(disagreement(ours, reference_i420), 0.001);
  lookup().mask_yuv(yuyv, ImageFormat::yuyv, ours);
  EXPECT_LT(disagreement(ours, SkinModel::default_model().skin_mask(bgr_of_yuyv, 0.4f)), 0.001);
}

TEST(HalvedSkin, EachFormatAgreesWithTheFloatReference) {
  for (const CameraCalibration& camera : test::front_and_side_rig().cameras) {
    const cv::Mat bgr = noisy_scene(camera);
    const cv::Mat i420 = to_i420(bgr), yuyv = to_yuyv(i420);
    cv::Mat ours, bgr_of_i420, bgr_of_yuyv;
    cv::cvtColor(i420, bgr_of_i420, cv::COLOR_YUV2BGR_I420);
    cv::cvtColor(yuyv, bgr_of_yuyv, cv::COLOR_YUV2BGR_YUYV);

    const cv::Mat reference = reference_mask(bgr);
    ASSERT_GT(cv::countNonZero(reference), 500);
    lookup().mask_half(bgr, ImageFormat::bgr, ours);
    const double bgr_disagreement = disagreement(ours, reference);
    lookup().mask_half(i420, ImageFormat::i420, ours);
    const double i420_disagreement = disagreement(ours, reference_mask(bgr_of_i420));
    lookup().mask_half(yuyv, ImageFormat::yuyv, ours);
    const double yuyv_disagreement = disagreement(ours, reference_mask(bgr_of_yuyv));
    // BGR: the same exactly rounded means and the same colour decisions as the reference.
    EXPECT_EQ(bgr_disagreement, 0.0);
    // YUV: the mean is taken before the conversion to BGR instead of after it, which moves a
    // colour by about one unit; only pixels that close to the model's boundary change (0.7% of
    // this scene, whose noisy wall lies near it).
    EXPECT_LT(i420_disagreement, 0.01);
    EXPECT_LT(yuyv_disagreement, 0.01);
  }
}

}  // namespace
}  // namespace handgrid::tracker
