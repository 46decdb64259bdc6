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
      .option("iterations", "N", "most Baum-Welch iterations per action", "25");
  add_training_options(cli);
  if (!cli.parse(args)) return 0;
  recognition::HmmTrainingOptions options = training_options_from(cli);
  options.max_iterations = static_cast<int>(cli.get_int("iterations", 1, 1000));
  const recognition::Grammar grammar = formats::read_grammar(cli.get("grammar"));
  const auto dataset = formats::TrajectoryDataset::open(cli.get("DATASET_DIR"));
  std::vector<recognition::LabelledSequence> sequences;
  for (const auto& f : dataset.files()) sequences.push_back(labelled_sequence(dataset.read(f)));
  const recognition::FeatureDefinition features = feature_definition_from(cli, dataset.info().fps);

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
