// The vector rows of the fused halving and skin lookup (NEON on AArch64, SSE2 on x86-64) held bit
// for bit to their scalar definition, on the inputs where vector code goes wrong: every row
// length around the 8-pixel step, extreme values where rounding and widening matter, and frames
// of the simulated scene. In the aarch64 build these run as
// aarch64 code under qemu-aarch64, so they check the NEON rows the board runs.
#include "algorithms/tracker/halved_skin_rows.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <array>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace handgrid::tracker {
namespace {

// Random skin bits for every colour: neighbouring colours then decide differently, so a wrong
// channel order or a mean off by one shows in the mask.
std::vector<std::uint64_t> random_colour_bits(std::mt19937& rng) {
  std::vector<std::uint64_t> bricks(kColourBrickCount);
  for (std::uint64_t& word : bricks) word = (std::uint64_t{rng()} << 32) | rng();
  return bricks;
}

// The random table without the red-chroma gate, which holds only for tables of real skin.
SkinCells all_mixed(const std::vector<std::uint64_t>& bricks) { return {bricks.data()}; }

// The random bits kept only for colours that pass red_chroma_gate, so the gate holds and the
// vector BGR rows may decide whole blocks without the table.
std::vector<std::uint64_t> gated_colour_bits(std::mt19937& rng) {
  std::vector<std::uint64_t> bricks = random_colour_bits(rng);
  for (int c0 = 0; c0 < 256; ++c0) {
    for (int c1 = 0; c1 < 256; ++c1) {
      for (int c2 = 0; c2 < 256; ++c2) {
        const auto b = static_cast<std::uint8_t>(c0), g = static_cast<std::uint8_t>(c1),
                   r = static_cast<std::uint8_t>(c2);
        if (!red_chroma_gate(b, g, r)) {
          bricks[colour_brick(b, g, r)] &= ~(std::uint64_t{1} << brick_bit(b, g, r));
        }
      }
    }
  }
  return bricks;
}

struct Rows {
  std::vector<std::uint8_t> top, bottom, u, v;
  explicit Rows(int width) : top(6 * width), bottom(6 * width), u(width), v(width) {}
};

// Runs the three formats' vector and scalar rows over `rows` and expects equal masks.
void expect_vector_equals_scalar(const Rows& rows, int width, const SkinCells& table,
                                 const std::string& what) {
  std::vector<std::uint8_t> vector(width, 7), scalar_mask(width, 9);
  skin_row_bgr(rows.top.data(), rows.bottom.data(), width, table, vector.data());
  scalar::skin_row_bgr(rows.top.data(), rows.bottom.data(), width, table, scalar_mask.data());
  EXPECT_EQ(vector, scalar_mask) << "BGR, " << what << ", " << skin_row_variant();
  skin_row_yuyv(rows.top.data(), rows.bottom.data(), width, table, vector.data());
  scalar::skin_row_yuyv(rows.top.data(), rows.bottom.data(), width, table, scalar_mask.data());
  EXPECT_EQ(vector, scalar_mask) << "YUYV, " << what << ", " << skin_row_variant();
  skin_row_i420(rows.top.data(), rows.bottom.data(), rows.u.data(), rows.v.data(), width, table,
                vector.data());
  scalar::skin_row_i420(rows.top.data(), rows.bottom.data(), rows.u.data(), rows.v.data(), width,
                        table, scalar_mask.data());
  EXPECT_EQ(vector, scalar_mask) << "I420, " << what << ", " << skin_row_variant();
}

TEST(SimdRows, EachTargetRunsItsVectorRows) {
#if defined(__aarch64__)
  EXPECT_STREQ(skin_row_variant(), "neon");
#elif defined(__x86_64__)
  EXPECT_STREQ(skin_row_variant(), "sse2");
#else
  GTEST_FAIL() << "no expected variant for this target: " << skin_row_variant();
#endif
}

TEST(SimdRows, EveryWidthAroundTheVectorStepEqualsTheScalarRows) {
  std::mt19937 rng(11);
  const std::vector<std::uint64_t> colours = random_colour_bits(rng);
  for (int width = 1; width <= 41; ++width) {
    Rows rows(width);
    for (auto* row : {&rows.top, &rows.bottom, &rows.u, &rows.v}) {
      for (std::uint8_t& byte : *row) byte = static_cast<std::uint8_t>(rng());
    }
    expect_vector_equals_scalar(rows, width, all_mixed(colours), "width " + std::to_string(width));
  }
}

TEST(SimdRows, ExtremeAndHalfwayValuesRoundAsTheScalarRows) {
  // Sums of four 255s need 10 bits; 254/255 and 0/1 mixes land exactly on the rounding
  // boundaries (x.25, x.5, x.75) that an 8-bit averaging shortcut gets wrong.
  std::mt19937 rng(5);
  const std::vector<std::uint64_t> colours = random_colour_bits(rng);
  constexpr int kWidth = 64;
  const std::array<std::uint8_t, 6> values{0, 1, 2, 127, 254, 255};
  for (int pattern = 0; pattern < 200; ++pattern) {
    Rows rows(kWidth);
    for (auto* row : {&rows.top, &rows.bottom, &rows.u, &rows.v}) {
      for (std::uint8_t& byte : *row) byte = values[rng() % values.size()];
    }
    expect_vector_equals_scalar(rows, kWidth, all_mixed(colours),
                                "pattern " + std::to_string(pattern));
  }
  Rows saturated(kWidth);
  for (auto* row : {&saturated.top, &saturated.bottom, &saturated.u, &saturated.v}) {
    std::memset(row->data(), 255, row->size());
  }
  expect_vector_equals_scalar(saturated, kWidth, all_mixed(colours), "all 255");
}

TEST(SimdRows, GatedBgrRowsEqualTheScalarRows) {
  // Colours around the gate's edges (red equal to another channel, chroma exactly an eighth of
  // red), so blocks mix passing and failing pixels, and all-grey blocks the gate rejects whole.
  std::mt19937 rng(23);
  const std::vector<std::uint64_t> colours = gated_colour_bits(rng);
  SkinCells table{colours.data()};
  table.red_chroma_gate = true;
  for (int width = 1; width <= 41; ++width) {
    for (int pattern = 0; pattern < 20; ++pattern) {
      Rows rows(width);
      for (int p = 0; p < 2 * width; ++p) {
        const auto red = static_cast<std::uint8_t>(rng());
        const auto low = static_cast<std::uint8_t>(red - red / 8 + static_cast<int>(rng() % 3) - 1);
        const std::array<std::uint8_t, 3> near_edge{low, red, static_cast<std::uint8_t>(rng())};
        for (auto* row : {&rows.top, &rows.bottom}) {
          for (int k = 0; k < 3; ++k) {
            const bool grey = pattern % 4 == 0;
            (*row)[3 * p + k] = grey ? red : near_edge[rng() % 3];
          }
        }
      }
      std::vector<std::uint8_t> vector(width, 7), scalar_mask(width, 9);
      skin_row_bgr(rows.top.data(), rows.bottom.data(), width, table, vector.data());
      scalar::skin_row_bgr(rows.top.data(), rows.bottom.data(), width, table, scalar_mask.data());
      ASSERT_EQ(vector, scalar_mask) << "width " << width << ", pattern " << pattern;
    }
  }
}

// The simulated scene at the camera's size, blurred and noisy like a sensor picture.
cv::Mat simulated_frame(const CameraCalibration& camera) {
  cv::Mat image = test::render_cubes(
      camera, {640, 480}, {{0.55, 0.10, 0.12}, {1.12, 0.18, 0.09}, {0.85, 0.3, 0.2}}, 0.06);
  cv::GaussianBlur(image, image, {5, 5}, 1.2);
  cv::Mat noise(image.size(), CV_8UC3);
  cv::RNG rng(13);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 20);
  cv::add(image, noise, image);
  return image;
}

TEST(SimdRows, SimulatedFramesEqualTheScalarRows) {
  std::mt19937 rng(17);
  const std::vector<std::uint64_t> colours = random_colour_bits(rng);
  const SkinCells bgr_table = all_mixed(colours);
  const SkinCells yuv_table = all_mixed(colours);
  const std::vector<std::uint64_t> gated_colours = gated_colour_bits(rng);
  SkinCells gated_table{gated_colours.data()};
  gated_table.red_chroma_gate = true;
  std::array<int, 256> pixels_of_answer{};
  for (const CameraCalibration& camera : test::front_and_side_rig().cameras) {
    const cv::Mat bgr = simulated_frame(camera);
    cv::Mat i420, yuyv;
    cv::cvtColor(bgr, i420, cv::COLOR_BGR2YUV_I420);
    const int w = bgr.cols, h = bgr.rows;
    const std::uint8_t* luma = i420.ptr<std::uint8_t>(0);
    const std::uint8_t* u = luma + w * h;
    const std::uint8_t* v = u + w * h / 4;
    // YUYV with the I420 samples: each chroma row serves two luma rows.
    yuyv.create(h, w, CV_8UC2);
    for (int y = 0; y < h; ++y) {
      std::uint8_t* out = yuyv.ptr<std::uint8_t>(y);
      for (int x = 0; x < w / 2; ++x) {
        out[4 * x] = luma[y * w + 2 * x];
        out[4 * x + 1] = u[(y / 2) * (w / 2) + x];
        out[4 * x + 2] = luma[y * w + 2 * x + 1];
        out[4 * x + 3] = v[(y / 2) * (w / 2) + x];
      }
    }
    const int half_w = w / 2;
    std::vector<std::uint8_t> vector(half_w), scalar_mask(half_w);
    for (int y = 0; y < h / 2; ++y) {
      const std::string row = "row " + std::to_string(y);
      skin_row_bgr(bgr.ptr(2 * y), bgr.ptr(2 * y + 1), half_w, bgr_table, vector.data());
      scalar::skin_row_bgr(bgr.ptr(2 * y), bgr.ptr(2 * y + 1), half_w, bgr_table,
                           scalar_mask.data());
      ASSERT_EQ(vector, scalar_mask) << "BGR " << row;
      for (const std::uint8_t answer : scalar_mask) ++pixels_of_answer[answer];
      skin_row_bgr(bgr.ptr(2 * y), bgr.ptr(2 * y + 1), half_w, gated_table, vector.data());
      scalar::skin_row_bgr(bgr.ptr(2 * y), bgr.ptr(2 * y + 1), half_w, gated_table,
                           scalar_mask.data());
      ASSERT_EQ(vector, scalar_mask) << "gated BGR " << row;
      skin_row_yuyv(yuyv.ptr(2 * y), yuyv.ptr(2 * y + 1), half_w, yuv_table, vector.data());
      scalar::skin_row_yuyv(yuyv.ptr(2 * y), yuyv.ptr(2 * y + 1), half_w, yuv_table,
                            scalar_mask.data());
      ASSERT_EQ(vector, scalar_mask) << "YUYV " << row;
      const std::uint8_t* y_top = luma + static_cast<std::size_t>(2 * y) * w;
      skin_row_i420(y_top, y_top + w, u + y * half_w, v + y * half_w, half_w, yuv_table,
                    vector.data());
      scalar::skin_row_i420(y_top, y_top + w, u + y * half_w, v + y * half_w, half_w, yuv_table,
                            scalar_mask.data());
      ASSERT_EQ(vector, scalar_mask) << "I420 " << row;
    }
  }
  // Both answers were compared many times.
  EXPECT_GT(pixels_of_answer[255], 1000);
  EXPECT_GT(pixels_of_answer[0], 1000);
  EXPECT_EQ(pixels_of_answer[0] + pixels_of_answer[255], 2 * 320 * 240);
}

}  // namespace
}  // namespace handgrid::tracker
