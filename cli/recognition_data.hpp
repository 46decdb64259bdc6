// Turning a labelled trajectory dataset into what the recogniser trains and is scored on, and
// the defaults `train`, `evaluate` and `decode` share.
#pragma once

#include "algorithms/recognition/feature_definition.hpp"
#include "algorithms/recognition/recogniser_training.hpp"
#include "base/command_line.hpp"
#include "formats/trajectory_dataset.hpp"

#include <filesystem>
#include <vector>

namespace handgrid::cli {

std::vector<recognition::ZoneBox> zone_boxes(const std::vector<formats::Zone>& zones);

recognition::LabelledSequence labelled_sequence(const formats::TrajectorySequence& sequence);

// <share>/handgrid/tower-task.grammar.yaml, beside the binary in a build tree or a prefix.
std::filesystem::path default_grammar_file();
// <share>/handgrid/tower-task.model.yaml, trained by the build (cli/CMakeLists.txt).
std::filesystem::path default_model_file();

// The model and feature options `train` and `evaluate` both take, declared once so that a model
// evaluated is a model `train` can make.
void add_training_options(CommandLine& cli);
recognition::HmmTrainingOptions training_options_from(const CommandLine& cli);
// The default feature definition at the dataset's `fps`, changed by those options.
recognition::FeatureDefinition feature_definition_from(const CommandLine& cli, double fps);

}  // namespace handgrid::cli
