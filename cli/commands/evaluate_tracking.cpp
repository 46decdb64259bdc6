// handgrid evaluate-tracking: tracking accuracy against truth.csv over one or more recordings.
#include "base/command_line.hpp"
#include "cli/commands/recording_tracking.hpp"
#include "cli/subcommand.hpp"

#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

namespace handgrid::cli {
namespace {

std::string hand_json(const tracker::HandAccuracy& a) {
  char text[512];
  std::snprintf(text, sizeof text,
                "{\"frames_in_volume\":%d,\"valid_fraction\":%.4f,"
                "\"mean_error_m\":[%.4f,%.4f,%.4f],\"error_std_m\":[%.4f,%.4f,%.4f],"
                "\"rmse_3d_m\":%.4f,\"max_error_m\":%.4f}",
                a.frames_in_volume, a.valid_fraction(), a.mean_error_m[0], a.mean_error_m[1],
                a.mean_error_m[2], a.error_std_m[0], a.error_std_m[1], a.error_std_m[2],
                a.rmse_3d_m, a.max_error_m);
  return text;
}

std::string hand_line(const char* name, const tracker::HandAccuracy& a) {
  char text[256];
  std::snprintf(text, sizeof text,
                "  %-5s valid %6.2f%% of %5d  std x/y/z %.4f %.4f %.4f m  mean %+.4f %+.4f %+.4f m"
                "  rmse %.4f m  max %.3f m\n",
                name, 100.0 * a.valid_fraction(), a.frames_in_volume, a.error_std_m[0],
                a.error_std_m[1], a.error_std_m[2], a.mean_error_m[0], a.mean_error_m[1],
                a.mean_error_m[2], a.rmse_3d_m, a.max_error_m);
  return text;
}

void print_accuracy(const std::string& title, const tracker::TrackingAccuracy& a) {
  std::cout << title << "\n"
            << hand_line("left", a.left) << hand_line("right", a.right) << "  swaps " << a.swaps
            << " (" << a.swapped_frames << " frames crossed)\n";
}

}  // namespace

int run_evaluate_tracking(const Arguments& args) {
  CommandLine cli("handgrid evaluate-tracking DIR...",
                  "Runs the tracker on each recording (or reads --track for a single one) and\n"
                  "compares it with the recording's truth.csv: per hand the share of frames it is\n"
                  "reported while truly inside the volume of interest, the per-axis mean and\n"
                  "standard deviation of the error, the 3D RMSE, and left/right swaps.");
  cli.option("config", "FILE", "handgridd configuration whose tracker keys to use")
      .option("track", "FILE", "an existing track.csv of the (single) recording instead")
      .option("lose-camera", "CAM",
              "leave camera CAM (0 or 1) out from --lose-after-s on, as when it is lost, and "
              "measure only the frames tracked without it")
      .option("lose-after-s", "SECONDS", "when --lose-camera starts (default 1)")
      .flag("json", "print one JSON line with the totals instead of the table");
  add_pipeline_flags(cli);
  add_skin_model_option(cli);
  Arguments dirs, options;
  split_recording_arguments(cli, args, dirs, options);
  if (!cli.parse(options)) return 0;
  if (dirs.empty()) throw UsageError("handgrid evaluate-tracking: give at least one DIR");
  if (cli.has("track") && dirs.size() != 1) {
    throw UsageError("handgrid evaluate-tracking: --track needs exactly one DIR");
  }
  tracker::TrackerConfig config =
      tracker_config_for(cli.has("config") ? cli.get("config") : std::string());
  apply_pipeline_flags(cli, config);
  const tracker::SkinModel skin = skin_model_for(cli);
  const bool json = cli.get_flag("json");
  std::optional<CameraLoss> loss;
  double lose_after_s = 1.0;
  if (cli.has("lose-camera")) {
    loss = CameraLoss{static_cast<std::size_t>(cli.get_int("lose-camera", 0, 1)), 0};
    if (cli.has("lose-after-s")) lose_after_s = cli.get_double("lose-after-s", 0.0, 3600.0);
  }

  tracker::TrackingAccuracyAccumulator total(config.grid);
  for (const std::string& dir : dirs) {
    const formats::RecordingReader recording = formats::RecordingReader::open(dir);
    if (recording.truth().empty()) {
      throw UsageError("handgrid evaluate-tracking: " + dir + " has no truth.csv");
    }
    std::vector<formats::TruthRow> truth = recording.truth();
    std::string title = dir;
    if (loss) {
      loss->from_pair = static_cast<std::size_t>(lose_after_s * recording.info().fps);
      if (loss->from_pair >= recording.frames().size()) {
        throw UsageError("handgrid evaluate-tracking: --lose-after-s is past the end of " + dir);
      }
      const std::int64_t first_lost_frame = recording.frames()[loss->from_pair].frame;
      std::erase_if(truth,
                    [&](const formats::TruthRow& row) { return row.frame < first_lost_frame; });
      title += " (cam" + std::to_string(loss->camera) + " lost from pair " +
               std::to_string(loss->from_pair) + ": frames tracked from one camera only)";
    }
    const std::vector<formats::TrackRow> track =
        cli.has("track") ? formats::read_track(cli.get("track"))
                         : track_recording(recording, config, skin,
                                           "handgrid evaluate-tracking " + dir, {}, loss);
    tracker::TrackingAccuracyAccumulator one(config.grid);
    add_to_accuracy(truth, track, one);
    add_to_accuracy(truth, track, total);
    if (!json) print_accuracy(title, one.result());
  }
  const tracker::TrackingAccuracy a = total.result();
  if (json) {
    std::cout << "{\"recordings\":" << dirs.size() << ",\"left\":" << hand_json(a.left)
              << ",\"right\":" << hand_json(a.right) << ",\"swaps\":" << a.swaps
              << ",\"swapped_frames\":" << a.swapped_frames << "}\n";
  } else if (dirs.size() > 1) {
    print_accuracy("all " + std::to_string(dirs.size()) + " recordings", a);
  }
  return 0;
}

}  // namespace handgrid::cli
