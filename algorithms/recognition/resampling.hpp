// Puts positions captured at another rate (a tracker running at 30 Hz, jittered timestamps) on
// the models' frame grid, and maps each input row back to its nearest grid frame so that a
// decoder can still write one output row per input row.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace handgrid::recognition {

struct ResampledTrack {
  std::vector<std::int64_t> t_us;                     // t0 + k / fps
  std::vector<std::optional<cv::Vec3d>> positions_m;  // empty where a neighbour is missing
  std::vector<std::size_t> frame_of_input;            // nearest grid frame per input row
};

// t_us must be non-decreasing. Linear interpolation between the two input rows around each grid
// time; a grid time next to a missing input (or in a gap longer than max_gap_s) is missing.
ResampledTrack resample(const std::vector<std::int64_t>& t_us,
                        const std::vector<std::optional<cv::Vec3d>>& positions_m, double fps,
                        double max_gap_s = 0.1);

// True when the median row interval is within 1% of 1/fps, so resampling would change nothing.
bool is_at_rate(const std::vector<std::int64_t>& t_us, double fps);

}  // namespace handgrid::recognition
