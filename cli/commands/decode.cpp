// handgrid decode: decodes both hands' actions from a track.csv or a trajectory CSV with a
// trained model, one actions.csv row per input row.
#include "base/command_line.hpp"
#include "cli/commands/track_decoding.hpp"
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

InputTrack read_input(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  InputTrack track;
  if (header.rfind("frame,t_us,left_valid", 0) == 0) {
    track = input_track(formats::read_track(file));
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
