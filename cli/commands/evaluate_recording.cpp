// handgrid evaluate-recording: the recogniser on the tracker's output, scored against the
// recordings' truth.csv with the same general-movement and strict accuracy as evaluate.
#include "algorithms/recognition/recognition_scores.hpp"
#include "base/command_line.hpp"
#include "cli/commands/recording_tracking.hpp"
#include "cli/commands/track_decoding.hpp"
#include "cli/progress_line.hpp"
#include "cli/recognition_data.hpp"
#include "cli/subcommand.hpp"
#include "formats/actions_file.hpp"
#include "formats/model_file.hpp"
#include "formats/zones_file.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>

namespace handgrid::cli {

namespace {

using recognition::RecognitionScores;

struct RecordingScores {
  std::string dir;
  RecognitionScores hand[2];  // left, right
};

// Decoded actions per frame of the recording, from an actions.csv or by tracking and decoding.
struct DecodedRecording {
  std::map<std::int64_t, std::pair<Action, Action>> by_frame;  // left, right
  std::string source;  // what names the decoded actions in an error
};

DecodedRecording from_actions_file(const std::string& file) {
  DecodedRecording decoded;
  decoded.source = file;
  for (const auto& row : formats::read_actions(file)) {
    decoded.by_frame[row.frame] = {row.left_action, row.right_action};
  }
  return decoded;
}

// The true palm positions as a perfect tracker would report them: decoding these instead of the
// tracker's output tells the recogniser's share of the error from the tracker's.
std::vector<formats::TrackRow> truth_as_track(const std::vector<formats::TruthRow>& truth) {
  std::vector<formats::TrackRow> rows;
  for (const formats::TruthRow& t : truth) {
    formats::TrackRow row;
    row.frame = t.frame;
    row.t_us = t.t_us;
    row.left_valid = t.left_m.has_value();
    row.right_valid = t.right_m.has_value();
    if (t.left_m) row.left_m = *t.left_m;
    if (t.right_m) row.right_m = *t.right_m;
    rows.push_back(row);
  }
  return rows;
}

DecodedRecording from_track(const std::vector<formats::TrackRow>& rows,
                            const recognition::RecognitionModel& model,
                            const std::vector<recognition::ZoneBox>& zones, bool online,
                            const recognition::OnlineDecoderOptions& options,
                            const std::string& source) {
  const InputTrack track = input_track(rows);
  const recognition::WorkflowLabels labels = decode_track(model, zones, track, online, options);
  DecodedRecording decoded;
  decoded.source = source;
  for (std::size_t i = 0; i < track.frame.size(); ++i) {
    decoded.by_frame[track.frame[i]] = {labels.left[i], labels.right[i]};
  }
  return decoded;
}

// Every truth row is scored; a frame the decoded actions lack is an error, since leaving it
// out would score a tracker that drops frames on the frames it kept.
RecordingScores score(const std::string& dir, const std::vector<formats::TruthRow>& truth,
                      const DecodedRecording& decoded) {
  std::vector<Action> truth_labels[2], decoded_labels[2];
  for (const formats::TruthRow& t : truth) {
    const auto found = decoded.by_frame.find(t.frame);
    if (found == decoded.by_frame.end()) {
      throw UsageError("handgrid evaluate-recording: " + decoded.source + " has no row for frame " +
                       std::to_string(t.frame) + " of " + dir +
                       "/truth.csv; decode the whole recording");
    }
    truth_labels[0].push_back(t.left_action);
    truth_labels[1].push_back(t.right_action);
    decoded_labels[0].push_back(found->second.first);
    decoded_labels[1].push_back(found->second.second);
  }
  RecordingScores scores;
  scores.dir = dir;
  for (int h = 0; h < 2; ++h) scores.hand[h].add(truth_labels[h], decoded_labels[h]);
  return scores;
}

constexpr const char* kHandNames[2] = {"left", "right"};

void print_scores(const std::string& title, const RecognitionScores (&hand)[2]) {
  std::printf("%s\n", title.c_str());
  for (int h = 0; h < 2; ++h) {
    std::printf("  %-5s general-movement accuracy %.4f, strict %.4f, %lld frames\n", kHandNames[h],
                hand[h].general_movement_accuracy(), hand[h].strict_accuracy(), hand[h].frames());
  }
}

void print_confusion(const char* hand_name, const RecognitionScores& s) {
  std::printf("%s hand, frames by true action (rows) and decoded action (columns):\n%14s",
              hand_name, "");
  for (const Action a : kAllActions) std::printf(" %13s", std::string(action_name(a)).c_str());
  std::printf("\n");
  for (std::size_t i = 0; i < kAllActions.size(); ++i) {
    std::printf("%14s", std::string(action_name(kAllActions[i])).c_str());
    for (std::size_t j = 0; j < kAllActions.size(); ++j) std::printf(" %13lld", s.counts[i][j]);
    std::printf("\n");
  }
}

void write_hand_json(std::ostream& out, const RecognitionScores& s, bool with_confusion) {
  out << "{\"general_movement_accuracy\": " << s.general_movement_accuracy()
      << ", \"strict_accuracy\": " << s.strict_accuracy() << ", \"frames\": " << s.frames();
  if (with_confusion) {
    out << ", \"confusion\": [";
    for (std::size_t i = 0; i < s.counts.size(); ++i) {
      out << (i ? ", " : "") << "[";
      for (std::size_t j = 0; j < s.counts.size(); ++j) out << (j ? ", " : "") << s.counts[i][j];
      out << "]";
    }
    out << "]";
  }
  out << "}";
}

// JSON string contents: the folder names are the only free text in the report.
std::string json_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

void write_report(const std::filesystem::path& file, const std::string& decoder,
                  std::optional<double> online_latency_s,
                  const std::vector<RecordingScores>& recordings,
                  const RecognitionScores (&total)[2]) {
  std::ofstream out(file);
  out << "{\n  \"format\": \"handgrid-recording-evaluation/1\",\n  \"decoder\": \"" << decoder
      << "\",\n";
  if (online_latency_s) out << "  \"online_latency_s\": " << *online_latency_s << ",\n";
  out << "  \"actions\": [";
  for (std::size_t i = 0; i < kAllActions.size(); ++i) {
    out << (i ? ", " : "") << "\"" << action_name(kAllActions[i]) << "\"";
  }
  out << "],\n  \"recordings\": [";
  for (std::size_t r = 0; r < recordings.size(); ++r) {
    out << (r ? "," : "") << "\n    {\"dir\": \"" << json_escaped(recordings[r].dir) << "\"";
    for (int h = 0; h < 2; ++h) {
      out << ", \"" << kHandNames[h] << "\": ";
      write_hand_json(out, recordings[r].hand[h], false);
    }
    out << "}";
  }
  out << "\n  ],\n  \"hands\": {";
  for (int h = 0; h < 2; ++h) {
    out << (h ? "," : "") << "\n    \"" << kHandNames[h] << "\": ";
    write_hand_json(out, total[h], true);
  }
  out << "\n  }\n}\n";
  if (!out) throw std::runtime_error("handgrid evaluate-recording: cannot write " + file.string());
}

}  // namespace

int run_evaluate_recording(const Arguments& args) {
  CommandLine cli("handgrid evaluate-recording DIR...",
                  "Runs the tracker on each recording (or reads --track, or scores the decoded\n"
                  "--actions, for a single one), decodes both hands' assembly steps from its\n"
                  "positions with a trained model, and scores them against the recording's\n"
                  "truth.csv as handgrid evaluate does: per hand general-movement and strict\n"
                  "accuracy, per recording and over all, and the confusion matrices. With\n"
                  "--from-truth it decodes the true positions instead, which tells the\n"
                  "tracker's share of the error from the recogniser's.");
  cli.option("model", "FILE", "model file (handgrid-model/1) from handgrid train",
             default_model_file().string())
      .option("zones", "FILE",
              "any YAML file with a zones: list (handgrid.yaml, dataset.yaml); needed unless "
              "--actions")
      .option("config", "FILE", "handgridd configuration whose tracker keys to use")
      .option("track", "FILE", "an existing track.csv of the (single) recording instead")
      .option("actions", "FILE",
              "an existing actions.csv (handgrid decode) of the (single) recording: score it only")
      .flag("from-truth",
            "decode the true palm positions of truth.csv instead of tracking (the recogniser's "
            "share of the error)")
      .flag("online", "use the daemon's fixed-point online decoder instead of offline Viterbi")
      .option("latency", "S", "online decoder latency bound, seconds", "0.3")
      .option("out", "FILE", "JSON report to write");
  add_pipeline_flags(cli);
  add_skin_model_option(cli);
  Arguments dirs, options;
  split_recording_arguments(cli, args, dirs, options);
  if (!cli.parse(options)) return 0;
  if (dirs.empty()) throw UsageError("handgrid evaluate-recording: give at least one DIR");
  const bool from_actions = cli.has("actions");
  if (from_actions && cli.has("track")) {
    throw UsageError("handgrid evaluate-recording: give --track or --actions, not both");
  }
  if ((from_actions || cli.has("track")) && dirs.size() != 1) {
    throw UsageError("handgrid evaluate-recording: --track and --actions need exactly one DIR");
  }
  const bool from_truth = cli.get_flag("from-truth");
  if (from_truth && (from_actions || cli.has("track"))) {
    throw UsageError("handgrid evaluate-recording: --from-truth replaces --track and --actions");
  }
  if (from_actions && cli.get_flag("online")) {
    throw UsageError(
        "handgrid evaluate-recording: --online chooses the decoder, and --actions is decoded "
        "already");
  }
  if (!from_actions && !cli.has("zones")) {
    throw UsageError(
        "handgrid evaluate-recording: give --zones FILE (e.g. the handgrid.yaml "
        "whose workspace the recordings show)");
  }
  const bool online = cli.get_flag("online");
  recognition::OnlineDecoderOptions decoder_options;
  decoder_options.max_latency_s = cli.get_double("latency", 0.0, 10.0);

  std::optional<recognition::RecognitionModel> model;
  std::vector<recognition::ZoneBox> zones;
  if (!from_actions) {
    model = formats::read_model(cli.get("model"));
    zones = zone_boxes(formats::read_zones(cli.get("zones")));
  }
  tracker::TrackerConfig config =
      tracker_config_for(cli.has("config") ? cli.get("config") : std::string());
  apply_pipeline_flags(cli, config);
  const bool tracks = !from_actions && !cli.has("track") && !from_truth;
  const std::optional<tracker::SkinModel> skin =
      tracks ? std::optional(skin_model_for(cli)) : std::nullopt;

  std::vector<RecordingScores> recordings;
  RecognitionScores total[2];
  ProgressLine progress("handgrid evaluate-recording", static_cast<long long>(dirs.size()));
  for (const std::string& dir : dirs) {
    const formats::RecordingReader recording = formats::RecordingReader::open(dir);
    if (recording.truth().empty()) {
      throw UsageError("handgrid evaluate-recording: " + dir + " has no truth.csv");
    }
    DecodedRecording decoded;
    if (from_actions) {
      decoded = from_actions_file(cli.get("actions"));
    } else if (from_truth) {
      decoded = from_track(truth_as_track(recording.truth()), *model, zones, online,
                           decoder_options, dir + "/truth.csv");
    } else if (cli.has("track")) {
      decoded = from_track(formats::read_track(cli.get("track")), *model, zones, online,
                           decoder_options, cli.get("track"));
    } else {
      const auto rows =
          track_recording(recording, config, *skin, "handgrid evaluate-recording: tracking " + dir);
      decoded =
          from_track(rows, *model, zones, online, decoder_options, "the decoded track of " + dir);
    }
    recordings.push_back(score(dir, recording.truth(), decoded));
    for (int h = 0; h < 2; ++h) total[h].add(recordings.back().hand[h]);
    progress.update(static_cast<long long>(recordings.size()));
  }
  progress.finish();

  std::string decoder =
      from_actions ? "from " + cli.get("actions") : (online ? "online" : "offline");
  if (from_truth) decoder += ", true positions";
  for (const RecordingScores& r : recordings) print_scores(r.dir + " (" + decoder + ")", r.hand);
  if (recordings.size() > 1) {
    print_scores("all " + std::to_string(recordings.size()) + " recordings (" + decoder + ")",
                 total);
  }
  for (int h = 0; h < 2; ++h) print_confusion(kHandNames[h], total[h]);
  if (cli.has("out")) {
    std::optional<double> latency_s;
    if (online) {
      latency_s =
          recognition::OnlineWorkflowDecoder(*model, zones, decoder_options).latency_frames() /
          model->features.fps;
    }
    write_report(cli.get("out"), from_actions ? "actions file" : decoder, latency_s, recordings,
                 total);
  }
  return 0;
}

}  // namespace handgrid::cli
