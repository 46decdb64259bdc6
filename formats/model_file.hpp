// Recognition model files (handgrid-model/1, docs/recognition.md): YAML that a person can read
// and diff — the grammar, the feature definition and normalisation, and per hand the action
// transitions and every action HMM's states with their moves, means and variances.
#pragma once

#include "algorithms/recognition/recognition_model.hpp"

#include <filesystem>

namespace handgrid::formats {

void write_model(const std::filesystem::path& file, const recognition::RecognitionModel& model);
// Throws FormatError naming the line of anything missing or inconsistent.
recognition::RecognitionModel read_model(const std::filesystem::path& file);

}  // namespace handgrid::formats
