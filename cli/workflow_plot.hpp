// A picture like the paper's Fig. 6: for each hand the true and the decoded action over time,
// as step plots one above the other, written as PNG.
#pragma once

#include "algorithms/core/action.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace handgrid::cli {

struct LabelTrack {
  std::string title;
  std::vector<Action> labels;
};

void write_workflow_plot(const std::filesystem::path& png, double fps,
                         const std::vector<LabelTrack>& tracks);

}  // namespace handgrid::cli
