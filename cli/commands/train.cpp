// handgrid train: fits both hands' composite HMMs to a labelled trajectory dataset and writes
// the model file the decoder and the daemon load.
#include "base/command_line.hpp"
#include "cli/progress_line.hpp"
#include "cli/recognition_data.hpp"
#include "cli/subcommand.hpp"
#include "formats/grammar_file.hpp"
#include "formats/model_file.hpp"

#include <iostream>

namespace handgrid::cli {

int run_train(const Arguments& args) {
  CommandLine cli("handgrid train",
                  "Trains the assembly-step recogniser on a labelled trajectory dataset\n"
                  "(handgrid-trajectories/1): per hand one left-to-right HMM per action of the\n"
                  "grammar (Baum-Welch), joined into a composite HMM, written as a model file\n"
                  "(handgrid-model/1, docs/recognition.md).");
  cli.positional("DATASET_DIR", "the trajectory dataset folder")
      .option("out", "FILE", "model file to write", std::nullopt, true)
      .option("states", "N", "states per action HMM", "6")
      .option("grammar", "FILE", "grammar file (handgrid-grammar/1)",
              default_grammar_file().string())
      .option("variance-floor", "V", "variance floor in normalised feature units", "0.2")
      .option("smoothing", "H", "half-width in frames of the smoothing before each difference", "2")
      .option("context-min", "N",
              "variant models per predecessor action seen before at least N segments (0: none)",
              "0")
      .option("duration-floor", "F",
              "shortest duration of each action as a fraction of its 10th-percentile "
              "segment (0: off)",
              "0")
      .option("max-states", "N", "most states an action HMM gets from --duration-floor", "60")
      .flag("no-zone-dwell",
            "leave out the per-zone seconds since the palm entered it (the paper's features)")
      .option("zone-dwell-cap", "S", "most seconds the zone-dwell features count", "10")
      .flag("other-hand", "each hand's HMMs also see the other hand's features (as the paper)")
      .option("iterations", "N", "most Baum-Welch iterations per action", "25");
  if (!cli.parse(args)) return 0;
  recognition::HmmTrainingOptions options;
  options.states = static_cast<int>(cli.get_int("states", 2, 30));
  options.variance_floor = cli.get_double("variance-floor", 1e-3, 10.0);
  options.max_iterations = static_cast<int>(cli.get_int("iterations", 1, 1000));
  options.context_min_segments = static_cast<int>(cli.get_int("context-min", 0, 1000000));
  options.duration_floor = cli.get_double("duration-floor", 0.0, 1.0);
  options.max_states = static_cast<int>(cli.get_int("max-states", 2, 200));
  const recognition::Grammar grammar = formats::read_grammar(cli.get("grammar"));
  const auto dataset = formats::TrajectoryDataset::open(cli.get("DATASET_DIR"));
  std::vector<recognition::LabelledSequence> sequences;
  for (const auto& f : dataset.files()) sequences.push_back(labelled_sequence(dataset.read(f)));
  recognition::FeatureDefinition features = recognition::default_feature_definition();
  features.fps = dataset.info().fps;
  features.smoothing_half_width = static_cast<int>(cli.get_int("smoothing", 0, 30));
  features.zone_dwell = !cli.get_flag("no-zone-dwell");
  features.zone_dwell_cap_s = cli.get_double("zone-dwell-cap", 0.1, 60.0);
  features.other_hand = cli.get_flag("other-hand");

  ProgressLine progress("handgrid train", static_cast<long long>(grammar.left.actions.size() +
                                                                 grammar.right.actions.size()));
  const auto model = recognition::train_recognition_model(
      grammar, features, zone_boxes(dataset.info().zones), sequences, options,
      [&](int done, int) { progress.update(done); });
  progress.finish();
  formats::write_model(cli.get("out"), model);
  std::cout << "handgrid train: " << sequences.size() << " sequences, " << options.states
            << " states per action, model written to " << cli.get("out") << "\n";
  return 0;
}

}  // namespace handgrid::cli
