#include "algorithms/recognition/centred_filter.hpp"

#include <algorithm>
#include <stdexcept>

namespace handgrid::recognition {

CentredFilter::CentredFilter(std::vector<double> weights)
    : weights_(std::move(weights)), half_width_(static_cast<int>(weights_.size() / 2)) {
  if (weights_.size() % 2 != 1) throw std::invalid_argument("CentredFilter needs odd length");
}

cv::Vec3d CentredFilter::output_at(long long t, long long last_index) const {
  cv::Vec3d sum(0, 0, 0);
  for (int k = 0; k < static_cast<int>(weights_.size()); ++k) {
    const long long i = std::clamp(t + k - half_width_, 0LL, last_index);
    sum += weights_[k] * window_[static_cast<std::size_t>(i - window_start_)];
  }
  return sum;
}

void CentredFilter::push(const cv::Vec3d& x, std::vector<cv::Vec3d>& out) {
  window_.push_back(x);
  ++received_;
  while (emitted_ + half_width_ < received_) {
    out.push_back(output_at(emitted_, received_ - 1));
    ++emitted_;
    // Index 0 stays while outputs near the start still clamp to it.
    while (window_start_ < emitted_ - half_width_) {
      window_.pop_front();
      ++window_start_;
    }
  }
}

void CentredFilter::finish(std::vector<cv::Vec3d>& out) {
  while (emitted_ < received_) {
    out.push_back(output_at(emitted_, received_ - 1));
    ++emitted_;
  }
  window_.clear();
  window_start_ = received_ = emitted_ = 0;
}

std::vector<double> smoothed_derivative_weights(int smoothing_half_width, double fps) {
  // Binomial row of 2h + 1 taps, normalised.
  std::vector<double> smooth{1.0};
  for (int i = 0; i < 2 * smoothing_half_width; ++i) {
    std::vector<double> next(smooth.size() + 1, 0.0);
    for (std::size_t j = 0; j < smooth.size(); ++j) {
      next[j] += 0.5 * smooth[j];
      next[j + 1] += 0.5 * smooth[j];
    }
    smooth = next;
  }
  const std::vector<double> difference{-0.5 * fps, 0.0, 0.5 * fps};
  std::vector<double> weights(smooth.size() + 2, 0.0);
  for (std::size_t i = 0; i < smooth.size(); ++i) {
    for (std::size_t j = 0; j < difference.size(); ++j) weights[i + j] += smooth[i] * difference[j];
  }
  return weights;
}

}  // namespace handgrid::recognition
