// Skin histogram: parametric prior, learning from labelled pixels, back projection.
#include "algorithms/tracker/skin_model.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace handgrid::tracker {
namespace {

constexpr int kHueRange = 180;  // OpenCV 8-bit hue is degrees / 2
constexpr int kSaturationRange = 256;

// 0 at `from`, 1 at `to`, linear between; `from` > `to` gives a falling edge.
double ramp(double x, double from, double to) {
  return std::clamp((x - from) / (to - from), 0.0, 1.0);
}

// Skin membership of a hue (OpenCV units) and saturation (fraction of full scale). Light skin
// is pinkish at low saturation and turns yellower only as saturation grows, so the upper hue
// bound rises with saturation; that separates it from beige walls and paper, which sit at hue
// ~20..30 with saturation below ~0.2.
double skin_prior(double hue, double saturation) {
  const double signed_hue = hue < kHueRange / 2 ? hue : hue - kHueRange;  // red at 0
  const double saturation_term = ramp(saturation, 0.13, 0.18) * ramp(saturation, 0.78, 0.68);
  const double hue_upper = std::clamp(13.0 + 20.0 * (saturation - 0.15), 13.0, 22.0);
  const double hue_term =
      ramp(signed_hue, -11.0, -8.0) * ramp(signed_hue, hue_upper + 3.0, hue_upper);
  // Strongly saturated pure reds to magentas are fabric (a maroon shirt), not skin: skin that
  // saturated is always yellower.
  const double saturated_red = ramp(saturation, 0.5, 0.6) * ramp(signed_hue, 4.0, 1.0);
  return hue_term * saturation_term * (1.0 - saturated_red);
}

void check_bins(int hue_bins, int saturation_bins) {
  if (hue_bins < 1 || hue_bins > kHueRange || saturation_bins < 1 ||
      saturation_bins > kSaturationRange) {
    throw std::invalid_argument(
        "skin model: hue bins must be in 1..180 and saturation bins in "
        "1..256, got " +
        std::to_string(hue_bins) + " x " + std::to_string(saturation_bins));
  }
}

}  // namespace

SkinModel::SkinModel(int hue_bins, int saturation_bins, std::vector<float> probability)
    : hue_bins_(hue_bins), saturation_bins_(saturation_bins), probability_(std::move(probability)) {
  check_bins(hue_bins, saturation_bins);
  if (probability_.size() != static_cast<std::size_t>(hue_bins) * saturation_bins) {
    throw std::invalid_argument("skin model: probability table has " +
                                std::to_string(probability_.size()) + " entries, expected " +
                                std::to_string(hue_bins * saturation_bins));
  }
  for (float p : probability_) {
    if (!(p >= 0.f && p <= 1.f))
      throw std::invalid_argument("skin model: probability outside [0, 1]");
  }
  // Hue values above 179 do not occur in 8-bit HSV; map them to the last bin so lookups stay in
  // range for any byte.
  for (int h = 0; h < 256; ++h) {
    hue_bin_of_[h] = static_cast<std::uint8_t>(std::min(h, kHueRange - 1) * hue_bins / kHueRange);
  }
  for (int s = 0; s < 256; ++s) {
    saturation_bin_of_[s] = static_cast<std::uint8_t>(s * saturation_bins / kSaturationRange);
  }
}

SkinModel SkinModel::default_model(int hue_bins, int saturation_bins) {
  check_bins(hue_bins, saturation_bins);
  std::vector<float> probability(static_cast<std::size_t>(hue_bins) * saturation_bins);
  for (int hb = 0; hb < hue_bins; ++hb) {
    for (int sb = 0; sb < saturation_bins; ++sb) {
      const double hue = (hb + 0.5) * kHueRange / hue_bins;
      const double saturation = (sb + 0.5) * kSaturationRange / saturation_bins / 255.0;
      probability[static_cast<std::size_t>(hb) * saturation_bins + sb] =
          static_cast<float>(skin_prior(hue, saturation));
    }
  }
  return SkinModel(hue_bins, saturation_bins, std::move(probability));
}

SkinModel SkinModel::learn(const std::vector<cv::Mat>& bgr_images,
                           const std::vector<cv::Mat>& masks, int hue_bins, int saturation_bins) {
  check_bins(hue_bins, saturation_bins);
  if (bgr_images.size() != masks.size()) {
    throw std::invalid_argument("skin model: need one mask per image");
  }
  // Bin lookups come from a model with the requested binning.
  const SkinModel binning(hue_bins, saturation_bins,
                          std::vector<float>(static_cast<std::size_t>(hue_bins) * saturation_bins));
  std::vector<double> skin(binning.probability_.size()), all(binning.probability_.size());
  cv::Mat hsv;
  for (std::size_t i = 0; i < bgr_images.size(); ++i) {
    const cv::Mat& bgr = bgr_images[i];
    const cv::Mat& mask = masks[i];
    if (bgr.type() != CV_8UC3 || mask.type() != CV_8UC1 || bgr.size() != mask.size()) {
      throw std::invalid_argument("skin model: image " + std::to_string(i) +
                                  " must be CV_8UC3 with a CV_8UC1 mask of the same size");
    }
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    for (int y = 0; y < hsv.rows; ++y) {
      const cv::Vec3b* row = hsv.ptr<cv::Vec3b>(y);
      const std::uint8_t* label = mask.ptr<std::uint8_t>(y);
      for (int x = 0; x < hsv.cols; ++x) {
        if (row[x][2] < kMinValue) continue;
        const std::size_t bin =
            static_cast<std::size_t>(binning.hue_bin_of_[row[x][0]]) * saturation_bins +
            binning.saturation_bin_of_[row[x][1]];
        all[bin] += 1.0;
        if (label[x] == 255) skin[bin] += 1.0;
      }
    }
  }
  std::vector<float> probability(skin.size());
  for (std::size_t bin = 0; bin < skin.size(); ++bin) {
    probability[bin] = all[bin] > 0.0 ? static_cast<float>(skin[bin] / all[bin]) : 0.f;
  }
  return SkinModel(hue_bins, saturation_bins, std::move(probability));
}

cv::Mat SkinModel::back_project(const cv::Mat& bgr) const {
  cv::Mat hsv, probability;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  back_project_hsv(hsv, probability);
  return probability;
}

cv::Mat SkinModel::skin_mask(const cv::Mat& bgr, float threshold) const {
  cv::Mat hsv, mask;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  skin_mask_hsv(hsv, threshold, mask);
  return mask;
}

void SkinModel::back_project_hsv(const cv::Mat& hsv, cv::Mat& probability) const {
  CV_Assert(hsv.type() == CV_8UC3);
  probability.create(hsv.size(), CV_32F);
  for (int y = 0; y < hsv.rows; ++y) {
    const cv::Vec3b* in = hsv.ptr<cv::Vec3b>(y);
    float* out = probability.ptr<float>(y);
    for (int x = 0; x < hsv.cols; ++x) out[x] = probability_hsv(in[x][0], in[x][1], in[x][2]);
  }
}

void SkinModel::skin_mask_hsv(const cv::Mat& hsv, float threshold, cv::Mat& mask) const {
  CV_Assert(hsv.type() == CV_8UC3);
  mask.create(hsv.size(), CV_8U);
  for (int y = 0; y < hsv.rows; ++y) {
    const cv::Vec3b* in = hsv.ptr<cv::Vec3b>(y);
    std::uint8_t* out = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < hsv.cols; ++x) {
      out[x] = probability_hsv(in[x][0], in[x][1], in[x][2]) >= threshold ? 255 : 0;
    }
  }
}

}  // namespace handgrid::tracker
