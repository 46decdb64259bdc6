#include "algorithms/recognition/resampling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handgrid::recognition {

ResampledTrack resample(const std::vector<std::int64_t>& t_us,
                        const std::vector<std::optional<cv::Vec3d>>& positions_m, double fps,
                        double max_gap_s) {
  if (t_us.size() != positions_m.size()) {
    throw std::invalid_argument("resample: one time per position expected");
  }
  ResampledTrack out;
  if (t_us.empty()) return out;
  const double period_us = 1e6 / fps;
  const std::int64_t t0 = t_us.front();
  const auto frames = static_cast<std::size_t>(
                          std::floor(static_cast<double>(t_us.back() - t0) / period_us + 1e-9)) +
                      1;
  std::size_t i = 0;  // input row at or before the grid time
  for (std::size_t k = 0; k < frames; ++k) {
    const double t = static_cast<double>(t0) + static_cast<double>(k) * period_us;
    while (i + 1 < t_us.size() && static_cast<double>(t_us[i + 1]) <= t) ++i;
    out.t_us.push_back(static_cast<std::int64_t>(std::llround(t)));
    const std::size_t j = std::min(i + 1, t_us.size() - 1);
    const auto& a = positions_m[i];
    const auto& b = positions_m[j];
    const double span = static_cast<double>(t_us[j] - t_us[i]);
    const double w =
        span > 0 ? std::clamp((t - static_cast<double>(t_us[i])) / span, 0.0, 1.0) : 0.0;
    // A grid time on an input row (within rounding of the microsecond clock) takes that row.
    constexpr double kOnRow = 1e-3;
    if (a && w < kOnRow) {
      out.positions_m.push_back(*a);
    } else if (b && w > 1.0 - kOnRow) {
      out.positions_m.push_back(*b);
    } else if (!a || !b || span > max_gap_s * 1e6) {
      out.positions_m.emplace_back();
    } else {
      out.positions_m.push_back((1.0 - w) * *a + w * *b);
    }
  }
  for (const std::int64_t t : t_us) {
    const double k = std::round(static_cast<double>(t - t0) / period_us);
    out.frame_of_input.push_back(std::min(frames - 1, static_cast<std::size_t>(std::max(0.0, k))));
  }
  return out;
}

bool is_at_rate(const std::vector<std::int64_t>& t_us, double fps) {
  if (t_us.size() < 2) return true;
  std::vector<std::int64_t> dt;
  for (std::size_t i = 1; i < t_us.size(); ++i) dt.push_back(t_us[i] - t_us[i - 1]);
  std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
  const double median = static_cast<double>(dt[dt.size() / 2]);
  return std::abs(median - 1e6 / fps) <= 0.01 * 1e6 / fps;
}

}  // namespace handgrid::recognition
