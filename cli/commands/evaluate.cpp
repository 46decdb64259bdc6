// handgrid evaluate: cross-validation of the recogniser split by subject (paper V: 11 folds),
// with general-movement and strict accuracy per hand, confusion matrices, a JSON report and a
// plot of true against decoded labels.
#include "algorithms/recognition/recognition_scores.hpp"
#include "algorithms/recognition/workflow_decoding.hpp"
#include "base/command_line.hpp"
#include "cli/progress_line.hpp"
#include "cli/recognition_data.hpp"
#include "cli/subcommand.hpp"
#include "cli/workflow_plot.hpp"
#include "formats/grammar_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>

namespace handgrid::cli {

namespace {

using recognition::HandSide;
using recognition::RecognitionScores;

struct HandResult {
  RecognitionScores offline;         // float Viterbi over whole sequences
  RecognitionScores online;          // fixed-point fixed-lag decoder, as the daemon runs it
  std::vector<double> fold_general;  // offline general-movement accuracy per fold
};

recognition::WorkflowLabels decode_online(const recognition::RecognitionModel& model,
                                          const std::vector<recognition::ZoneBox>& zones,
                                          const recognition::LabelledSequence& s,
                                          double latency_s) {
  recognition::OnlineDecoderOptions options;
  options.max_latency_s = latency_s;
  recognition::OnlineWorkflowDecoder decoder(model, zones, options);
  recognition::OnlineWorkflowOutput out;
  for (std::size_t t = 0; t < s.left_m.size(); ++t) decoder.push(s.left_m[t], s.right_m[t], out);
  decoder.finish(out);
  recognition::WorkflowLabels labels;
  for (const auto& f : out.left.frames) labels.left.push_back(f.action);
  for (const auto& f : out.right.frames) labels.right.push_back(f.action);
  return labels;
}

void write_confusion(std::ostream& out, const RecognitionScores& s) {
  out << "[";
  for (std::size_t i = 0; i < s.counts.size(); ++i) {
    out << (i ? ", " : "") << "[";
    for (std::size_t j = 0; j < s.counts.size(); ++j) out << (j ? ", " : "") << s.counts[i][j];
    out << "]";
  }
  out << "]";
}

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double sd(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0;
  for (const double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

void write_report(const std::filesystem::path& file, int folds, int subjects,
                  double online_latency_s, const std::map<HandSide, HandResult>& results) {
  std::ofstream out(file);
  out << "{\n  \"format\": \"handgrid-evaluation/1\",\n  \"folds\": " << folds
      << ",\n  \"subjects\": " << subjects << ",\n  \"online_latency_s\": " << online_latency_s
      << ",\n  \"actions\": [";
  for (std::size_t i = 0; i < kAllActions.size(); ++i) {
    out << (i ? ", " : "") << "\"" << action_name(kAllActions[i]) << "\"";
  }
  out << "],\n  \"hands\": {\n";
  bool first = true;
  for (const auto& [hand, r] : results) {
    out << (first ? "" : ",\n") << "    \"" << recognition::hand_side_name(hand) << "\": {\n"
        << "      \"general_movement_accuracy\": " << r.offline.general_movement_accuracy()
        << ",\n      \"general_movement_accuracy_fold_sd\": " << sd(r.fold_general)
        << ",\n      \"strict_accuracy\": " << r.offline.strict_accuracy()
        << ",\n      \"online_general_movement_accuracy\": " << r.online.general_movement_accuracy()
        << ",\n      \"online_strict_accuracy\": " << r.online.strict_accuracy()
        << ",\n      \"frames\": " << r.offline.frames() << ",\n      \"confusion\": ";
    write_confusion(out, r.offline);
    out << "\n    }";
    first = false;
  }
  out << "\n  }\n}\n";
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

int run_evaluate(const Arguments& args) {
  CommandLine cli("handgrid evaluate",
                  "Cross-validates the recogniser on a labelled trajectory dataset, splitting by\n"
                  "subject: each fold trains on the other subjects and decodes its own. Prints\n"
                  "general-movement and strict accuracy per hand (offline Viterbi, and the\n"
                  "fixed-point online decoder), writes the confusion matrices as JSON and a plot\n"
                  "of true against decoded labels of the first test sequence.");
  cli.positional("DATASET_DIR", "the trajectory dataset folder")
      .option("folds", "N", "cross-validation folds (subjects are split evenly)", "11")
      .option("out", "FILE", "JSON report to write")
      .option("plot", "FILE", "PNG of true vs decoded labels (default: beside --out)")
      .option("latency", "S", "online decoder latency bound, seconds", "0.3");
  add_training_options(cli);
  if (!cli.parse(args)) return 0;
  const auto dataset = formats::TrajectoryDataset::open(cli.get("DATASET_DIR"));
  const recognition::Grammar grammar = formats::read_grammar(cli.get("grammar"));
  const auto zones = zone_boxes(dataset.info().zones);
  const recognition::HmmTrainingOptions options = training_options_from(cli);
  const double latency_s = cli.get_double("latency", 0.0, 10.0);
  const auto subjects = dataset.subjects();
  const int folds =
      static_cast<int>(cli.get_int("folds", 2, static_cast<long long>(subjects.size())));

  std::map<std::string, int> fold_of_subject;
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    fold_of_subject[subjects[i]] = static_cast<int>(i * folds / subjects.size());
  }
  std::vector<formats::TrajectorySequence> sequences;
  for (const auto& f : dataset.files()) sequences.push_back(dataset.read(f));
  const recognition::FeatureDefinition features = feature_definition_from(cli, dataset.info().fps);

  // The decoder keeps the bound unless the features alone look further ahead.
  const double online_latency_s =
      std::max(features.lookahead_frames(),
               static_cast<int>(std::floor(latency_s * features.fps + 1e-9))) /
      features.fps;
  std::map<HandSide, HandResult> results;
  std::vector<LabelTrack> plot;
  ProgressLine progress("handgrid evaluate", folds);
  for (int fold = 0; fold < folds; ++fold) {
    std::vector<recognition::LabelledSequence> train;
    std::vector<const formats::TrajectorySequence*> test;
    for (const auto& s : sequences) {
      if (fold_of_subject.at(s.subject) == fold) {
        test.push_back(&s);
      } else {
        train.push_back(labelled_sequence(s));
      }
    }
    const auto model =
        recognition::train_recognition_model(grammar, features, zones, train, options);
    RecognitionScores fold_scores[2];
    for (const formats::TrajectorySequence* s : test) {
      const auto data = labelled_sequence(*s);
      const auto decoded = recognition::decode_sequence(model, zones, data.left_m, data.right_m);
      const auto online = decode_online(model, zones, data, latency_s);
      fold_scores[0].add(data.left_labels, decoded.left);
      fold_scores[1].add(data.right_labels, decoded.right);
      results[HandSide::left].online.add(data.left_labels, online.left);
      results[HandSide::right].online.add(data.right_labels, online.right);
      if (fold == 0 && s == test.front()) {
        const std::string name = s->subject + "_" + s->sequence;
        plot.push_back({"right hand, true labels (" + name + ")", data.right_labels});
        plot.push_back({"right hand, recognised", decoded.right});
        plot.push_back({"left hand, true labels (" + name + ")", data.left_labels});
        plot.push_back({"left hand, recognised", decoded.left});
      }
    }
    for (const HandSide hand : recognition::kBothHands) {
      const RecognitionScores& f = fold_scores[hand == HandSide::left ? 0 : 1];
      results[hand].offline.add(f);
      results[hand].fold_general.push_back(f.general_movement_accuracy());
    }
    progress.update(fold + 1);
  }
  progress.finish();

  for (const auto& [hand, r] : results) {
    std::printf(
        "%-5s hand: general-movement accuracy %.4f (fold sd %.4f), strict %.4f; online "
        "(fixed point, latency %.2f s) %.4f / %.4f; %lld frames\n",
        std::string(recognition::hand_side_name(hand)).c_str(),
        r.offline.general_movement_accuracy(), sd(r.fold_general), r.offline.strict_accuracy(),
        online_latency_s, r.online.general_movement_accuracy(), r.online.strict_accuracy(),
        r.offline.frames());
  }
  std::filesystem::path plot_file;
  if (cli.has("plot")) {
    plot_file = cli.get("plot");
  } else if (cli.has("out")) {
    plot_file = std::filesystem::path(cli.get("out")).replace_extension(".png");
  }
  if (cli.has("out")) {
    write_report(cli.get("out"), folds, static_cast<int>(subjects.size()), online_latency_s,
                 results);
  }
  if (!plot_file.empty()) write_workflow_plot(plot_file, dataset.info().fps, plot);
  return 0;
}

}  // namespace handgrid::cli
