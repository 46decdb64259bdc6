// Turning a labelled trajectory dataset into what the recogniser trains and is scored on, and
// the defaults `train`, `evaluate` and `decode` share.
#pragma once

#include "algorithms/recognition/recogniser_training.hpp"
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

}  // namespace handgrid::cli
