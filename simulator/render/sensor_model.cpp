// Noise comes from a fixed table of standard normal samples indexed by a fast hash generator: a
// full-quality normal generator would cost more than the rendering itself.
#include "simulator/render/sensor_model.hpp"

#include "simulator/render/material.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace handgrid::sim {

namespace {

constexpr std::size_t kNormalTableSize = 1u << 16;

const std::vector<float>& standard_normal_table() {
  static const std::vector<float> table = [] {
    std::mt19937 random(20240611u);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    std::vector<float> values(kNormalTableSize);
    for (float& v : values) v = normal(random);
    return values;
  }();
  return table;
}

constexpr int kEncodeSteps = 4096;

const std::array<float, kEncodeSteps + 1>& srgb_encoding_table() {
  static const std::array<float, kEncodeSteps + 1> table = [] {
    std::array<float, kEncodeSteps + 1> values{};
    for (int i = 0; i <= kEncodeSteps; ++i) {
      values[static_cast<std::size_t>(i)] =
          static_cast<float>(linear_to_srgb(static_cast<double>(i) / kEncodeSteps));
    }
    return values;
  }();
  return table;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

cv::Mat expose_image(const cv::Mat& linear_rgb, const RenderOptions& options,
                     std::int64_t frame_index, int camera_index) {
  cv::Mat soft;
  if (options.optical_blur_sigma_px > 0.0) {
    cv::GaussianBlur(linear_rgb, soft, cv::Size(0, 0), options.optical_blur_sigma_px);
  } else {
    soft = linear_rgb;
  }

  const std::vector<float>& normal = standard_normal_table();
  const auto& encode = srgb_encoding_table();
  std::uint64_t state =
      splitmix64(options.seed ^ splitmix64(static_cast<std::uint64_t>(frame_index) * 4 +
                                           static_cast<std::uint64_t>(camera_index)));
  std::uint64_t bits = 0;
  int bits_left = 0;
  auto next_normal = [&]() {
    if (bits_left == 0) {
      state ^= state << 13;
      state ^= state >> 7;
      state ^= state << 17;
      bits = state;
      bits_left = 4;
    }
    const float v = normal[bits & (kNormalTableSize - 1)];
    bits >>= 16;
    --bits_left;
    return v;
  };

  const int width = soft.cols, height = soft.rows;
  const double half_diagonal_sq = 0.25 * (width * width + height * height);
  const float read_variance = static_cast<float>(options.read_noise_dn * options.read_noise_dn);
  const float shot_gain = static_cast<float>(options.shot_noise_gain_dn);
  cv::Mat bgr(height, width, CV_8UC3);
  for (int v = 0; v < height; ++v) {
    const auto* in = soft.ptr<cv::Vec3f>(v);
    auto* out = bgr.ptr<cv::Vec3b>(v);
    const double dy = v - 0.5 * (height - 1);
    for (int u = 0; u < width; ++u) {
      const double dx = u - 0.5 * (width - 1);
      const float falloff =
          static_cast<float>(1.0 - options.vignetting * (dx * dx + dy * dy) / half_diagonal_sq);
      for (int c = 0; c < 3; ++c) {
        const float linear = std::clamp(in[u][c] * falloff, 0.0f, 1.0f);
        const float dn = encode[static_cast<std::size_t>(linear * kEncodeSteps + 0.5f)];
        const float sigma = std::sqrt(read_variance + shot_gain * dn);
        const float noisy = dn + sigma * next_normal();
        out[u][2 - c] = cv::saturate_cast<std::uint8_t>(noisy);
      }
    }
  }
  return bgr;
}

}  // namespace handgrid::sim
