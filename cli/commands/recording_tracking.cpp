// The tracker over a recording's frame pairs, and truth/track pairing.
#include "cli/commands/recording_tracking.hpp"

#include "cli/progress_line.hpp"
#include "daemon/config/daemon_config.hpp"
#include "daemon/daemon_setup.hpp"
#include "formats/skin_model_file.hpp"

#include <map>

namespace handgrid::cli {

tracker::TrackerConfig tracker_config_for(const std::string& config_file) {
  if (config_file.empty()) return tracker::TrackerConfig{};
  return daemon::tracker_config_from(daemon::load_config(config_file));
}

CommandLine& add_skin_model_option(CommandLine& cli) {
  return cli.option("skin-model", "FILE",
                    "skin model file (handgrid calibrate-skin) instead of the configuration's");
}

tracker::SkinModel skin_model_for(const CommandLine& cli) {
  if (cli.has("skin-model")) return formats::read_skin_model(cli.get("skin-model"));
  if (cli.has("config")) return daemon::skin_model_from(daemon::load_config(cli.get("config")));
  return tracker::SkinModel::default_model();
}

CommandLine& add_pipeline_flags(CommandLine& cli) {
  return cli.flag("fixed-point", "run the integer path of the tracker (the default)")
      .flag("float-reference", "run the float reference of the tracker instead");
}

void apply_pipeline_flags(const CommandLine& cli, tracker::TrackerConfig& config) {
  const bool fixed = cli.get_flag("fixed-point");
  const bool reference = cli.get_flag("float-reference");
  if (fixed && reference) {
    throw UsageError("give at most one of --fixed-point and --float-reference");
  }
  if (fixed) config.fixed_point = true;
  if (reference) config.fixed_point = false;
}

std::vector<formats::TrackRow> track_recording(const formats::RecordingReader& recording,
                                               const tracker::TrackerConfig& config,
                                               const tracker::SkinModel& skin,
                                               const std::string& task,
                                               const TrackedFrameSink& sink,
                                               const std::optional<CameraLoss>& loss) {
  tracker::HandTracker tracker(recording.calibration(), config, skin);
  const auto& frames = recording.frames();
  const std::size_t cameras = recording.info().cameras.size();
  std::vector<formats::TrackRow> rows;
  rows.reserve(frames.size());
  std::vector<cv::Mat> images(cameras);
  ProgressLine progress(task, static_cast<long long>(frames.size()));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    for (std::size_t c = 0; c < cameras; ++c) {
      const bool lost = loss && loss->camera == c && i >= loss->from_pair;
      images[c] = lost ? cv::Mat() : recording.read_image(c, frames[i].frame);
    }
    const tracker::TrackedHands hands = tracker.update(images, frames[i].t_us);
    formats::TrackRow row;
    row.frame = frames[i].frame;
    row.t_us = frames[i].t_us;
    row.left_valid = hands.left.valid;
    row.left_m = hands.left.position_m;
    row.right_valid = hands.right.valid;
    row.right_m = hands.right.position_m;
    if (sink) sink(frames[i].frame, images, tracker, hands);
    rows.push_back(row);
    progress.update(static_cast<long long>(i + 1));
  }
  progress.finish();
  return rows;
}

void add_to_accuracy(const std::vector<formats::TruthRow>& truth,
                     const std::vector<formats::TrackRow>& track,
                     tracker::TrackingAccuracyAccumulator& accumulator) {
  std::map<std::int64_t, const formats::TrackRow*> by_frame;
  for (const formats::TrackRow& row : track) by_frame[row.frame] = &row;
  for (const formats::TruthRow& t : truth) {
    const auto found = by_frame.find(t.frame);
    if (found == by_frame.end()) continue;
    const formats::TrackRow& r = *found->second;
    tracker::HandPairSample sample;
    sample.left_truth_m = t.left_m;
    sample.right_truth_m = t.right_m;
    if (r.left_valid) sample.left_estimate_m = r.left_m;
    if (r.right_valid) sample.right_estimate_m = r.right_m;
    accumulator.add(sample);
  }
  accumulator.end_sequence();
}

void split_recording_arguments(const CommandLine& cli, const std::vector<std::string>& args,
                               std::vector<std::string>& dirs, std::vector<std::string>& options) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0 && arg != "-h") {
      dirs.push_back(arg);
      continue;
    }
    options.push_back(arg);
    if (cli.takes_value(arg) && i + 1 < args.size()) options.push_back(args[++i]);
  }
}

}  // namespace handgrid::cli
