// Decoding both hands' actions from tracked positions, shared by the commands that decode a
// track.csv and that score decoded actions against a recording's truth.
#pragma once

#include "algorithms/recognition/recognition_model.hpp"
#include "algorithms/recognition/workflow_decoding.hpp"
#include "formats/track_file.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace handgrid::cli {

struct InputTrack {
  std::vector<std::int64_t> frame;
  std::vector<std::int64_t> t_us;
  std::vector<std::optional<cv::Vec3d>> hand[2];  // left, right; empty where not tracked
};

InputTrack input_track(const std::vector<formats::TrackRow>& rows);

// Both hands' labels, one per input row: offline Viterbi, or with `online` the daemon's
// fixed-point decoder with its latency bound. Input at another rate than the model's is
// resampled and each row takes the label of its nearest grid frame.
recognition::WorkflowLabels decode_track(const recognition::RecognitionModel& model,
                                         const std::vector<recognition::ZoneBox>& zones,
                                         const InputTrack& track, bool online,
                                         const recognition::OnlineDecoderOptions& options = {});

}  // namespace handgrid::cli
