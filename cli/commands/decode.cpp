// handgrid decode: decodes both hands' actions from a track.csv or a trajectory CSV with a
// trained model, one actions.csv row per input row.
#include "algorithms/recognition/resampling.hpp"
#include "algorithms/recognition/workflow_decoding.hpp"
#include "base/command_line.hpp"
#include "cli/recognition_data.hpp"
#include "cli/subcommand.hpp"
#include "formats/actions_file.hpp"
#include "formats/model_file.hpp"
#include "formats/track_file.hpp"
#include "formats/trajectory_dataset.hpp"
#include "formats/zones_file.hpp"

#include <fstream>
#include <iostream>

namespace handgrid::cli {

namespace {

struct InputTrack {
  std::vector<std::int64_t> frame;
  std::vector<std::int64_t> t_us;
  std::vector<std::optional<cv::Vec3d>> hand[2];
};

InputTrack read_input(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  InputTrack track;
  if (header.rfind("frame,t_us,left_valid", 0) == 0) {
    for (const auto& row : formats::read_track(file)) {
      track.frame.push_back(row.frame);
      track.t_us.push_back(row.t_us);
      track.hand[0].push_back(row.left_valid ? std::optional(row.left_m) : std::nullopt);
      track.hand[1].push_back(row.right_valid ? std::optional(row.right_m) : std::nullopt);
    }
  } else {
    // Anything else must be a trajectory CSV; its reader names what is wrong.
    const auto seq = formats::read_trajectory(file);
    for (std::size_t i = 0; i < seq.samples.size(); ++i) {
      track.frame.push_back(static_cast<std::int64_t>(i));
      track.t_us.push_back(seq.samples[i].t_us);
      track.hand[0].emplace_back(seq.samples[i].left_m);
      track.hand[1].emplace_back(seq.samples[i].right_m);
    }
  }
  return track;
}

// Both hands' labels, one per input row.
recognition::WorkflowLabels decode_track(const recognition::RecognitionModel& model,
                                         const std::vector<recognition::ZoneBox>& zones,
                                         const InputTrack& track, bool online) {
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
    recognition::OnlineWorkflowDecoder decoder(model, zones);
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

}  // namespace

int run_decode(const Arguments& args) {
  CommandLine cli("handgrid decode",
                  "Decodes the worker's assembly steps, per hand, from tracked positions\n"
                  "(track.csv) or a trajectory CSV with a trained model file. Input at another\n"
                  "rate than the model's is resampled. Writes actions.csv (formats.md), one row\n"
                  "per input row.");
  cli.option("model", "FILE", "model file (handgrid-model/1) from handgrid train",
             default_model_file().string())
      .option("zones", "FILE", "any YAML file with a zones: list (dataset.yaml, handgrid.yaml)",
              std::nullopt, true)
      .option("input", "FILE", "track.csv or trajectory CSV", std::nullopt, true)
      .option("out", "FILE", "actions.csv to write", std::nullopt, true)
      .flag("online", "use the daemon's fixed-point online decoder instead of offline Viterbi");
  if (!cli.parse(args)) return 0;
  const auto model = formats::read_model(cli.get("model"));
  const auto zones = zone_boxes(formats::read_zones(cli.get("zones")));
  const InputTrack track = read_input(cli.get("input"));
  const bool online = cli.get_flag("online");
  const auto labels = decode_track(model, zones, track, online);
  std::vector<formats::ActionRow> rows;
  for (std::size_t i = 0; i < track.t_us.size(); ++i) {
    rows.push_back({track.frame[i], track.t_us[i], labels.left[i], labels.right[i]});
  }
  formats::write_actions(cli.get("out"), rows);
  std::cout << "handgrid decode: " << rows.size() << " rows written to " << cli.get("out") << "\n";
  return 0;
}

}  // namespace handgrid::cli
