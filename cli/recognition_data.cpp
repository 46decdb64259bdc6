#include "cli/recognition_data.hpp"

#include "base/install_paths.hpp"

#include <algorithm>
#include <optional>
#include <string>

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

namespace {

// Action names separated by commas, e.g. "idle,assemble", for the option --`option`; `keyword`
// (none, all) stands for the empty list.
std::vector<Action> actions_from(const std::string& option, const std::string& keyword,
                                 const std::string& list) {
  std::vector<Action> actions;
  if (list == keyword) return actions;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t end = std::min(list.find(',', begin), list.size());
    const std::string name = list.substr(begin, end - begin);
    const std::optional<Action> action = parse_action(name);
    if (!action) {
      throw UsageError("--" + option + ": '" + name +
                       "' is not an action (idle, reach_cube, ..., assemble), or give " + keyword);
    }
    actions.push_back(*action);
    begin = end + 1;
  }
  return actions;
}

}  // namespace

void add_training_options(CommandLine& cli) {
  cli.option("states", "N", "states per action HMM", "6")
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
      // assemble by default: chosen on the tuning sets (docs/recognition.md), where it let the
      // right hand's assemble end where the hover after a placing begins.
      .option("early-exit", "ACTIONS",
              "comma-separated actions whose HMM states may each leave the action directly "
              "(none: off)",
              "assemble")
      .option("mixtures", "K",
              "Gaussian components per HMM state (1: one Gaussian, as the paper; mixtures are "
              "initialised by k-means and trained by Baum-Welch)",
              "1")
      .option("mixture-actions", "ACTIONS",
              "comma-separated actions whose states get --mixtures components, the others one "
              "(all: every action)",
              "all")
      .flag("no-zone-dwell",
            "leave out the per-zone seconds since the palm entered it (the paper's features)")
      .option("zone-dwell-cap", "S", "most seconds the zone-dwell features count", "10")
      .flag("dwell-from-zero",
            "count the dwell of a palm inside a zone at its first position from 0 (earlier "
            "builds), not from the cap")
      .flag("no-zone-rise",
            "leave out the per-zone height above the lowest point since the palm entered it")
      .option("zone-rise-smoothing", "S",
              "time constant in seconds of the height smoothing before the rise (0: none)", "0.05")
      .option("zone-soft-edge", "M",
              "grade each zone's activation over M metres across its surface (0: 0/1, as "
              "earlier builds)",
              "0.06")
      .flag("stillness",
            "add per hand the seconds the palm has stayed within --stillness-radius of where it "
            "settled")
      .option("stillness-radius", "M", "metres the smoothed palm may move and still be still",
              "0.03")
      .option("stillness-cap", "S", "most seconds the stillness clock counts", "5")
      .option("stillness-smoothing", "S",
              "time constant in seconds of the position smoothing before the stillness clock "
              "(0: none)",
              "0.1")
      .flag("other-hand", "each hand's HMMs also see the other hand's features (as the paper)")
      .option("grammar", "FILE", "grammar file (handgrid-grammar/1)",
              default_grammar_file().string());
}

recognition::HmmTrainingOptions training_options_from(const CommandLine& cli) {
  recognition::HmmTrainingOptions options;
  options.states = static_cast<int>(cli.get_int("states", 2, 30));
  options.variance_floor = cli.get_double("variance-floor", 1e-3, 10.0);
  options.context_min_segments = static_cast<int>(cli.get_int("context-min", 0, 1000000));
  options.duration_floor = cli.get_double("duration-floor", 0.0, 1.0);
  options.max_states = static_cast<int>(cli.get_int("max-states", 2, 200));
  options.early_exit_actions = actions_from("early-exit", "none", cli.get("early-exit"));
  options.mixtures = static_cast<int>(cli.get_int("mixtures", 1, 8));
  options.mixture_actions = actions_from("mixture-actions", "all", cli.get("mixture-actions"));
  return options;
}

recognition::FeatureDefinition feature_definition_from(const CommandLine& cli, double fps) {
  recognition::FeatureDefinition features = recognition::default_feature_definition();
  features.fps = fps;
  features.smoothing_half_width = static_cast<int>(cli.get_int("smoothing", 0, 30));
  features.zone_dwell = !cli.get_flag("no-zone-dwell");
  features.zone_dwell_cap_s = cli.get_double("zone-dwell-cap", 0.1, 60.0);
  features.zone_dwell_start_at_cap = !cli.get_flag("dwell-from-zero");
  features.zone_rise = !cli.get_flag("no-zone-rise");
  features.zone_rise_smoothing_s = cli.get_double("zone-rise-smoothing", 0.0, 10.0);
  features.zone_soft_edge_m = cli.get_double("zone-soft-edge", 0.0, 1.0);
  features.stillness = cli.get_flag("stillness");
  features.stillness_radius_m = cli.get_double("stillness-radius", 1e-3, 1.0);
  features.stillness_cap_s = cli.get_double("stillness-cap", 0.1, 60.0);
  features.stillness_smoothing_s = cli.get_double("stillness-smoothing", 0.0, 10.0);
  features.other_hand = cli.get_flag("other-hand");
  return features;
}

}  // namespace handgrid::cli
