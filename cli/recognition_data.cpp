#include "cli/recognition_data.hpp"

#include "base/install_paths.hpp"

namespace handgrid::cli {

std::vector<recognition::ZoneBox> zone_boxes(const std::vector<formats::Zone>& zones) {
  std::vector<recognition::ZoneBox> boxes;
  for (const formats::Zone& z : zones) boxes.push_back({z.name, z.min_m, z.max_m});
  return boxes;
}

recognition::LabelledSequence labelled_sequence(const formats::TrajectorySequence& sequence) {
  recognition::LabelledSequence out;
  for (const formats::TrajectorySample& s : sequence.samples) {
    out.left_m.emplace_back(s.left_m);
    out.right_m.emplace_back(s.right_m);
    out.left_labels.push_back(s.left_action);
    out.right_labels.push_back(s.right_action);
  }
  return out;
}

std::filesystem::path default_grammar_file() { return share_dir() / "tower-task.grammar.yaml"; }

std::filesystem::path default_model_file() { return share_dir() / "tower-task.model.yaml"; }

}  // namespace handgrid::cli
