// Skin colour as a hue-saturation histogram of P(skin | colour), used by histogram back
// projection to segment skin-coloured pixels (paper section III).
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace handgrid::tracker {

class SkinModel {
 public:
  static constexpr int kDefaultHueBins = 30;         // over OpenCV's 8-bit hue range 0..179
  static constexpr int kDefaultSaturationBins = 32;  // over 0..255
  // Below this value (HSV V, 0..255) hue and saturation are noise: such pixels are never skin.
  static constexpr int kMinValue = 20;

  // `probability` is hue-major (hue_bins rows of saturation_bins), each entry in [0, 1].
  SkinModel(int hue_bins, int saturation_bins, std::vector<float> probability);

  // A parametric prior of human skin under indoor light, light to dark tones: hue near red
  // (OpenCV 0..~20, wrapping from ~170) and saturation 0.15..0.7 of full scale. Greys, whites
  // and beige (low saturation, or yellower hue at low saturation) are rejected.
  static SkinModel default_model(int hue_bins = kDefaultHueBins,
                                 int saturation_bins = kDefaultSaturationBins);
  // Ratio histogram skin / all from labelled BGR images (mask 255 = skin, 0 = not skin). Bins
  // that no labelled pixel falls into get probability 0.
  static SkinModel learn(const std::vector<cv::Mat>& bgr_images, const std::vector<cv::Mat>& masks,
                         int hue_bins = kDefaultHueBins,
                         int saturation_bins = kDefaultSaturationBins);

  int hue_bins() const { return hue_bins_; }
  int saturation_bins() const { return saturation_bins_; }
  float bin_probability(int hue_bin, int saturation_bin) const {
    return probability_[static_cast<std::size_t>(hue_bin) * saturation_bins_ + saturation_bin];
  }
  // OpenCV 8-bit HSV: h 0..179, s and v 0..255.
  float probability_hsv(int h, int s, int v) const {
    if (v < kMinValue) return 0.f;
    return bin_probability(hue_bin_of_[h], saturation_bin_of_[s]);
  }

  // CV_32F per-pixel skin probability of a CV_8UC3 BGR image.
  cv::Mat back_project(const cv::Mat& bgr) const;
  // CV_8U mask, 255 where the probability is at least `threshold`.
  cv::Mat skin_mask(const cv::Mat& bgr, float threshold) const;

  // The same on an image already converted with cv::COLOR_BGR2HSV; outputs are reused when they
  // already have the right size and type.
  void back_project_hsv(const cv::Mat& hsv, cv::Mat& probability) const;
  void skin_mask_hsv(const cv::Mat& hsv, float threshold, cv::Mat& mask) const;

 private:
  int hue_bins_;
  int saturation_bins_;
  std::vector<float> probability_;
  std::array<std::uint8_t, 256> hue_bin_of_{};
  std::array<std::uint8_t, 256> saturation_bin_of_{};
};

}  // namespace handgrid::tracker
