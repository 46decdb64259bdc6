// A centred FIR filter over a stream of 3D samples, with the edges clamped to the first and last
// sample. Each output leaves as soon as its last input arrived, so run over a whole sequence
// (push everything, then finish) it gives exactly what it gives online.
#pragma once

#include <opencv2/core.hpp>

#include "algorithms/recognition/ring_queue.hpp"

#include <vector>

namespace handgrid::recognition {

class CentredFilter {
 public:
  // weights has odd length 2h + 1; output t is sum_k weights[k] * x[clamp(t + k - h)].
  explicit CentredFilter(std::vector<double> weights);

  int half_width() const { return half_width_; }
  // Appends outputs that became complete to out.
  void push(const cv::Vec3d& x, std::vector<cv::Vec3d>& out);
  // Emits the remaining outputs, clamping at the last input; the filter is then reset.
  void finish(std::vector<cv::Vec3d>& out);

 private:
  cv::Vec3d output_at(long long t, long long last_index) const;

  std::vector<double> weights_;
  int half_width_;
  RingQueue<cv::Vec3d> window_;  // inputs from index window_start_ on
  long long window_start_ = 0;
  long long received_ = 0;
  long long emitted_ = 0;
};

// Binomial smoothing of half-width h followed by a central difference, scaled to per second.
std::vector<double> smoothed_derivative_weights(int smoothing_half_width, double fps);

}  // namespace handgrid::recognition
