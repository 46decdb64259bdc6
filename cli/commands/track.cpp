// handgrid track: the tracker over a recording, written as track.csv, optionally with the
// annotated frame pairs an integrator checks camera placement by.
#include "base/command_line.hpp"
#include "cli/commands/frame_annotation.hpp"
#include "cli/commands/recording_tracking.hpp"
#include "cli/subcommand.hpp"

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace handgrid::cli {

int run_track(const Arguments& args) {
  CommandLine cli("handgrid track",
                  "Runs the hand tracker on a recording (handgrid-recording/1) and writes the\n"
                  "filtered hand positions as track.csv (formats.md). With --annotate it also\n"
                  "writes every frame pair with the skin mask tinted, the volume of interest\n"
                  "outlined and the two hands marked (L blue, R red).");
  cli.positional("DIR", "recording folder")
      .option("out", "FILE", "track.csv to write", std::nullopt, true)
      .option("config", "FILE", "handgridd configuration whose tracker keys to use")
      .option("annotate", "OUTDIR", "folder to write annotated frame pairs into (created)");
  add_pipeline_flags(cli);
  add_skin_model_option(cli);
  if (!cli.parse(args)) return 0;

  const formats::RecordingReader recording = formats::RecordingReader::open(cli.get("DIR"));
  tracker::TrackerConfig config =
      tracker_config_for(cli.has("config") ? cli.get("config") : std::string());
  apply_pipeline_flags(cli, config);
  const tracker::SkinModel skin = skin_model_for(cli);
  TrackedFrameSink sink;
  if (cli.has("annotate")) {
    const std::filesystem::path out_dir = cli.get("annotate");
    std::filesystem::create_directories(out_dir);
    sink = [&recording, out_dir](std::int64_t frame, const std::vector<cv::Mat>& images,
                                 const tracker::HandTracker& tracker,
                                 const tracker::TrackedHands& hands) {
      char name[32];
      std::snprintf(name, sizeof name, "%06lld.png", static_cast<long long>(frame));
      const cv::Mat picture = annotate_frame_pair(recording.calibration(), images, tracker, hands);
      if (!cv::imwrite((out_dir / name).string(), picture)) {
        throw std::runtime_error("handgrid track: cannot write " + (out_dir / name).string());
      }
    };
  }
  const std::vector<formats::TrackRow> rows =
      track_recording(recording, config, skin, "handgrid track", sink);
  formats::write_track(cli.get("out"), rows);
  std::cout << "handgrid track: wrote " << rows.size() << " rows to " << cli.get("out") << "\n";
  return 0;
}

}  // namespace handgrid::cli
