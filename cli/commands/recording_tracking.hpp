// Running the tracker over a recording, shared by the commands that track, evaluate and annotate.
#pragma once

#include "algorithms/tracker/hand_tracker.hpp"
#include "algorithms/tracker/tracking_accuracy.hpp"
#include "base/command_line.hpp"
#include "formats/recording.hpp"
#include "formats/track_file.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace handgrid::cli {

// The tracker settings of a handgridd configuration file; the built-in defaults when empty.
tracker::TrackerConfig tracker_config_for(const std::string& config_file);

// --skin-model FILE: a skin model learned by handgrid calibrate-skin.
CommandLine& add_skin_model_option(CommandLine& cli);
// --skin-model when given, else the tracker.skin_model of --config, else the built-in model.
tracker::SkinModel skin_model_for(const CommandLine& cli);

// --fixed-point and --float-reference: which pipeline runs, over the configuration's choice.
CommandLine& add_pipeline_flags(CommandLine& cli);
// Throws UsageError when both are given.
void apply_pipeline_flags(const CommandLine& cli, tracker::TrackerConfig& config);

// Called after every frame pair with its index, the images, the tracker (for its masks and grid)
// and what it reported.
using TrackedFrameSink =
    std::function<void(std::int64_t frame, const std::vector<cv::Mat>& images,
                       const tracker::HandTracker& tracker, const tracker::TrackedHands& hands)>;

// A camera left out of every frame set from the frame pair `from_pair` (an index into the
// recording's frames) on, as the daemon tracks when that camera is lost.
struct CameraLoss {
  std::size_t camera = 1;
  std::size_t from_pair = 0;
};

// One track.csv row per frame pair of the recording, with a progress line named `task`.
std::vector<formats::TrackRow> track_recording(const formats::RecordingReader& recording,
                                               const tracker::TrackerConfig& config,
                                               const tracker::SkinModel& skin,
                                               const std::string& task,
                                               const TrackedFrameSink& sink = {},
                                               const std::optional<CameraLoss>& loss = {});

// Feeds every frame that has truth into `accumulator`, pairing rows by frame index.
void add_to_accuracy(const std::vector<formats::TruthRow>& truth,
                     const std::vector<formats::TrackRow>& track,
                     tracker::TrackingAccuracyAccumulator& accumulator);

// For the commands that take any number of recording folders: the folders are the arguments
// that are neither options nor option values; the rest go to `options` for cli.parse().
void split_recording_arguments(const CommandLine& cli, const std::vector<std::string>& args,
                               std::vector<std::string>& dirs, std::vector<std::string>& options);

}  // namespace handgrid::cli
