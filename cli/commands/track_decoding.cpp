#include "cli/commands/track_decoding.hpp"

#include "algorithms/recognition/resampling.hpp"

namespace handgrid::cli {

InputTrack input_track(const std::vector<formats::TrackRow>& rows) {
  InputTrack track;
  for (const auto& row : rows) {
    track.frame.push_back(row.frame);
    track.t_us.push_back(row.t_us);
    track.hand[0].push_back(row.left_valid ? std::optional(row.left_m) : std::nullopt);
    track.hand[1].push_back(row.right_valid ? std::optional(row.right_m) : std::nullopt);
  }
  return track;
}

recognition::WorkflowLabels decode_track(const recognition::RecognitionModel& model,
                                         const std::vector<recognition::ZoneBox>& zones,
                                         const InputTrack& track, bool online,
                                         const recognition::OnlineDecoderOptions& options) {
  const double fps = model.features.fps;
  recognition::ResampledTrack grid[2];
  for (int h = 0; h < 2; ++h) {
    if (recognition::is_at_rate(track.t_us, fps)) {
      grid[h].positions_m = track.hand[h];
      for (std::size_t i = 0; i < track.hand[h].size(); ++i) grid[h].frame_of_input.push_back(i);
    } else {
      grid[h] = recognition::resample(track.t_us, track.hand[h], fps);
    }
  }
  recognition::WorkflowLabels labels;
  if (online) {
    recognition::OnlineWorkflowDecoder decoder(model, zones, options);
    recognition::OnlineWorkflowOutput out;
    for (std::size_t t = 0; t < grid[0].positions_m.size(); ++t) {
      decoder.push(grid[0].positions_m[t], grid[1].positions_m[t], out);
    }
    decoder.finish(out);
    for (const auto& f : out.left.frames) labels.left.push_back(f.action);
    for (const auto& f : out.right.frames) labels.right.push_back(f.action);
  } else {
    labels = recognition::decode_sequence(model, zones, grid[0].positions_m, grid[1].positions_m);
  }
  recognition::WorkflowLabels per_row;
  for (const std::size_t f : grid[0].frame_of_input) {
    per_row.left.push_back(labels.left.at(f));
    per_row.right.push_back(labels.right.at(f));
  }
  return per_row;
}

}  // namespace handgrid::cli
