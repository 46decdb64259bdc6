// Google Benchmark cases of the tracker kernels beside the OpenCV calls they replace, over image
// size (scale-space level) and grid step. Not a test: run bin/handgrid_tracker_kernels_benchmark.
#include "algorithms/tracker/halved_skin_lookup.hpp"
#include "algorithms/tracker/halved_skin_rows.hpp"
#include "algorithms/tracker/integer_kernels.hpp"
#include "algorithms/tracker/occupancy_likelihood.hpp"
#include "algorithms/tracker/occupancy_likelihood_q16.hpp"
#include "algorithms/tracker/skin_lookup.hpp"
#include "tests/algorithms/tracker_test_scene.hpp"

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

namespace handgrid::tracker {
namespace {

const RigCalibration& rig() {
  static const RigCalibration r = test::front_and_side_rig();
  return r;
}

cv::Mat scene(int level) {
  cv::Mat full = test::render_cubes(rig().cameras[0], {640, 480},
                                    {{0.62, 0.04, 0.07}, {1.08, 0.21, 0.14}}, 0.05);
  for (int k = 0; k < level; ++k) cv::resize(full, full, {full.cols / 2, full.rows / 2});
  return full;
}

void BM_HalveBgr(benchmark::State& state) {
  const cv::Mat image = scene(0);
  cv::Mat half;
  for (auto _ : state) halve_bgr(image, half);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(image.total()));
}
void BM_OpencvResizeArea(benchmark::State& state) {
  const cv::Mat image = scene(0);
  cv::Mat half;
  for (auto _ : state) cv::resize(image, half, {320, 240}, 0, 0, cv::INTER_AREA);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(image.total()));
}

void BM_SkinLookupMask(benchmark::State& state) {
  const cv::Mat image = scene(static_cast<int>(state.range(0)));
  static const SkinLookup lookup(SkinModel::default_model(), 0.4f);
  cv::Mat mask;
  for (auto _ : state) lookup.mask_bgr(image, mask);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(image.total()));
}
void BM_HsvHistogramMask(benchmark::State& state) {
  const cv::Mat image = scene(static_cast<int>(state.range(0)));
  const SkinModel model = SkinModel::default_model();
  cv::Mat hsv, mask;
  for (auto _ : state) {
    cv::cvtColor(image, hsv, cv::COLOR_BGR2HSV);
    model.skin_mask_hsv(hsv, 0.4f, mask);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(image.total()));
}

// The fused halving and lookup from 640x480 in each format: range(0) is an ImageFormat.
// The 640x480 scene in `format`: YUYV with the I420 samples, each chroma row serving two rows.
cv::Mat scene_in(ImageFormat format) {
  const cv::Mat bgr = scene(0);
  if (format == ImageFormat::bgr) return bgr;
  cv::Mat i420;
  cv::cvtColor(bgr, i420, cv::COLOR_BGR2YUV_I420);
  if (format == ImageFormat::i420) return i420;
  cv::Mat yuyv(480, 640, CV_8UC2);
  const std::uint8_t* y_plane = i420.ptr<std::uint8_t>(0);
  for (int y = 0; y < 480; ++y) {
    std::uint8_t* out = yuyv.ptr<std::uint8_t>(y);
    for (int x = 0; x < 320; ++x) {
      out[4 * x] = y_plane[y * 640 + 2 * x];
      out[4 * x + 1] = y_plane[640 * 480 + (y / 2) * 320 + x];
      out[4 * x + 2] = y_plane[y * 640 + 2 * x + 1];
      out[4 * x + 3] = y_plane[640 * 480 * 5 / 4 + (y / 2) * 320 + x];
    }
  }
  return yuyv;
}

void BM_HalvedSkinLookup(benchmark::State& state) {
  static const SkinLookup colours(SkinModel::default_model(), 0.4f);
  static const HalvedSkinLookup lookup(colours);
  const auto format = static_cast<ImageFormat>(state.range(0));
  const cv::Mat image = scene_in(format);
  cv::Mat mask;
  state.SetLabel(lookup.row_variant(format));
  for (auto _ : state) lookup.mask_half(image, format, mask);
  state.SetItemsProcessed(state.iterations() * 640 * 480);
}

// One variant of the fused rows over a 640x480 picture: range(0) an ImageFormat, range(1) 0 for
// the build's baseline rows (SSE2 or NEON), 1 for AVX2, 2 for SSSE3 (BGR). The table is the
// built-in model's BGR table for every format: the figures compare variants, not formats.
void BM_SkinRows(benchmark::State& state) {
  static const std::vector<std::uint64_t> bricks = [] {
    const SkinLookup colours(SkinModel::default_model(), 0.4f);
    std::vector<std::uint64_t> words(kColourBrickCount, 0);
    for (int b = 0; b < 256; ++b) {
      for (int g = 0; g < 256; ++g) {
        for (int r = 0; r < 256; ++r) {
          const auto b8 = static_cast<std::uint8_t>(b), g8 = static_cast<std::uint8_t>(g),
                     r8 = static_cast<std::uint8_t>(r);
          if (colours.is_skin(b8, g8, r8)) {
            words[colour_brick(b8, g8, r8)] |= std::uint64_t{1} << brick_bit(b8, g8, r8);
          }
        }
      }
    }
    return words;
  }();
  const SkinCells table{bricks.data()};
  const auto format = static_cast<ImageFormat>(state.range(0));
  auto bgr = skin_row_bgr;
  auto yuyv = skin_row_yuyv;
  auto i420 = skin_row_i420;
#if defined(__x86_64__)
  if (state.range(1) == 1) {
    if (!avx2::available()) {
      state.SkipWithError("this CPU has no AVX2");
      return;
    }
    bgr = avx2::skin_row_bgr;
    yuyv = avx2::skin_row_yuyv;
    i420 = avx2::skin_row_i420;
  }
  if (state.range(1) == 2) bgr = ssse3::skin_row_bgr;
  if (state.range(1) == 3) {
    if (!avx512::available()) {
      state.SkipWithError("this CPU has no AVX-512 VBMI");
      return;
    }
    bgr = avx512::skin_row_bgr;
  }
  static const char* const kVariants[] = {skin_row_variant(), "avx2", "ssse3", "avx512"};
  state.SetLabel(kVariants[state.range(1)]);
#else
  if (state.range(1) != 0) {
    state.SkipWithError("the AVX2, AVX-512 and SSSE3 rows are x86-64 code");
    return;
  }
  state.SetLabel(skin_row_variant());
#endif
  const cv::Mat image = scene_in(format);
  std::vector<std::uint8_t> mask(320 * 240);
  const std::uint8_t* y_plane = image.ptr<std::uint8_t>(0);
  for (auto _ : state) {
    for (int y = 0; y < 240; ++y) {
      std::uint8_t* out = mask.data() + 320 * y;
      if (format == ImageFormat::bgr) {
        bgr(image.ptr<std::uint8_t>(2 * y), image.ptr<std::uint8_t>(2 * y + 1), 320, table, out);
      } else if (format == ImageFormat::yuyv) {
        yuyv(image.ptr<std::uint8_t>(2 * y), image.ptr<std::uint8_t>(2 * y + 1), 320, table, out);
      } else {
        const std::uint8_t* u = y_plane + 640 * 480 + 320 * y;
        i420(y_plane + 640 * 2 * y, y_plane + 640 * (2 * y + 1), u, u + 320 * 240, 320, table, out);
      }
    }
    benchmark::DoNotOptimize(mask.data());
  }
  state.SetItemsProcessed(state.iterations() * 640 * 480);
}

// The lookup of a YUYV or I420 picture already at 320x240 (an MJPEG frame shrunk while
// decoding): range(0) is an ImageFormat.
void BM_MaskYuvAtScale(benchmark::State& state) {
  static const SkinLookup colours(SkinModel::default_model(), 0.4f);
  static const HalvedSkinLookup lookup(colours);
  const auto format = static_cast<ImageFormat>(state.range(0));
  cv::Mat half, i420, mask;
  cv::resize(scene(0), half, {320, 240}, 0, 0, cv::INTER_AREA);
  cv::cvtColor(half, i420, cv::COLOR_BGR2YUV_I420);
  cv::Mat image = i420;
  if (format == ImageFormat::yuyv) {
    image.create(240, 320, CV_8UC2);
    const std::uint8_t* y_plane = i420.ptr<std::uint8_t>(0);
    for (int y = 0; y < 240; ++y) {
      std::uint8_t* out = image.ptr<std::uint8_t>(y);
      for (int x = 0; x < 160; ++x) {
        out[4 * x] = y_plane[y * 320 + 2 * x];
        out[4 * x + 1] = y_plane[320 * 240 + (y / 2) * 160 + x];
        out[4 * x + 2] = y_plane[y * 320 + 2 * x + 1];
        out[4 * x + 3] = y_plane[320 * 240 * 5 / 4 + (y / 2) * 160 + x];
      }
    }
  }
  state.SetLabel(lookup.row_variant(format));
  for (auto _ : state) lookup.mask_yuv(image, format, mask);
  state.SetItemsProcessed(state.iterations() * 320 * 240);
}

// range(0): grid step in millimetres (50, 20, 10); masks at scale level 1.
template <bool kFixed>
void BM_CellLikelihoods(benchmark::State& state) {
  GridSpec grid;
  grid.step_m = static_cast<double>(state.range(0)) / 1000.0;
  const ScreenRectangles rectangles = ScreenRectangles::build(rig(), grid, 1);
  std::vector<cv::Mat> masks;
  for (const CameraCalibration& camera : rig().cameras) {
    cv::Mat half;
    halve_bgr(test::render_cubes(camera, {640, 480}, {{0.62, 0.04, 0.07}}, 0.05), half);
    masks.push_back(SkinModel::default_model().skin_mask(half, 0.4f));
  }
  OccupancyLikelihood reference(2);
  OccupancyLikelihoodQ16 fixed(2);
  std::vector<float> likelihood;
  std::vector<LikelihoodQ16> likelihood_q16;
  for (auto _ : state) {
    if constexpr (kFixed) {
      fixed.compute(rectangles, masks, likelihood_q16);
    } else {
      reference.compute(rectangles, masks, likelihood);
    }
  }
  state.SetItemsProcessed(state.iterations() * rectangles.cell_count());
}

BENCHMARK(BM_HalveBgr);
BENCHMARK(BM_OpencvResizeArea);
BENCHMARK(BM_HalvedSkinLookup)
    ->Arg(static_cast<int>(ImageFormat::bgr))
    ->Arg(static_cast<int>(ImageFormat::yuyv))
    ->Arg(static_cast<int>(ImageFormat::i420));
BENCHMARK(BM_SkinRows)
    ->Args({static_cast<int>(ImageFormat::bgr), 0})
    ->Args({static_cast<int>(ImageFormat::bgr), 2})
    ->Args({static_cast<int>(ImageFormat::bgr), 1})
    ->Args({static_cast<int>(ImageFormat::bgr), 3})
    ->Args({static_cast<int>(ImageFormat::yuyv), 0})
    ->Args({static_cast<int>(ImageFormat::yuyv), 1})
    ->Args({static_cast<int>(ImageFormat::i420), 0})
    ->Args({static_cast<int>(ImageFormat::i420), 1});
BENCHMARK(BM_MaskYuvAtScale)
    ->Arg(static_cast<int>(ImageFormat::yuyv))
    ->Arg(static_cast<int>(ImageFormat::i420));
BENCHMARK(BM_SkinLookupMask)->Arg(0)->Arg(1)->Arg(2);
BENCHMARK(BM_HsvHistogramMask)->Arg(0)->Arg(1)->Arg(2);
BENCHMARK(BM_CellLikelihoods<true>)->Arg(50)->Arg(20)->Arg(10);
BENCHMARK(BM_CellLikelihoods<false>)->Arg(50)->Arg(20)->Arg(10);

}  // namespace
}  // namespace handgrid::tracker

BENCHMARK_MAIN();
