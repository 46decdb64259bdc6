#include "formats/model_file.hpp"

#include "formats/format_error.hpp"
#include "formats/grammar_file.hpp"
#include "formats/yaml_fields.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace handgrid::formats {

namespace {

using recognition::CompositeHmm;
using recognition::HandSide;

constexpr std::string_view kModelExpected =
    "format: handgrid-model/1 with grammar:, features:, normalisation: and hands: {left, right}";
constexpr std::string_view kHandExpected = "{initial: ..., transitions: ..., actions: [...]}";
constexpr std::string_view kFeaturesExpected =
    "{fps, smoothing_half_width, max_bridged_gap, left_zones, right_zones}";
constexpr std::string_view kStateExpected =
    "{stay, next, skip, [leave,] mean: [...], variance: [...], [mixture: [...]]}";
constexpr std::string_view kComponentExpected = "{weight, mean: [...], variance: [...]}";

void emit_vector(YAML::Emitter& out, const Eigen::VectorXd& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < v.size(); ++i) out << v[i];
  out << YAML::EndSeq;
}

void emit_features(YAML::Emitter& out, const recognition::RecognitionModel& m) {
  const auto& f = m.features;
  out << YAML::Key << "features" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "fps" << YAML::Value << f.fps;
  out << YAML::Key << "smoothing_half_width" << YAML::Value << f.smoothing_half_width;
  out << YAML::Key << "max_bridged_gap" << YAML::Value << f.max_bridged_gap;
  out << YAML::Key << "left_zones" << YAML::Value << YAML::Flow << f.left_zones;
  out << YAML::Key << "right_zones" << YAML::Value << YAML::Flow << f.right_zones;
  out << YAML::Key << "zone_dwell" << YAML::Value << f.zone_dwell;
  out << YAML::Key << "zone_dwell_cap_s" << YAML::Value << f.zone_dwell_cap_s;
  out << YAML::Key << "zone_dwell_start_at_cap" << YAML::Value << f.zone_dwell_start_at_cap;
  out << YAML::Key << "zone_rise" << YAML::Value << f.zone_rise;
  out << YAML::Key << "zone_rise_smoothing_s" << YAML::Value << f.zone_rise_smoothing_s;
  out << YAML::Key << "zone_soft_edge_m" << YAML::Value << f.zone_soft_edge_m;
  out << YAML::Key << "stillness" << YAML::Value << f.stillness;
  out << YAML::Key << "stillness_radius_m" << YAML::Value << f.stillness_radius_m;
  out << YAML::Key << "stillness_cap_s" << YAML::Value << f.stillness_cap_s;
  out << YAML::Key << "stillness_smoothing_s" << YAML::Value << f.stillness_smoothing_s;
  out << YAML::Key << "other_hand" << YAML::Value << f.other_hand;
  out << YAML::Key << "dimensions" << YAML::Value << YAML::Flow << f.dimension_names();
  out << YAML::EndMap;
  out << YAML::Key << "normalisation" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "mean" << YAML::Value;
  emit_vector(out, m.normalisation.mean);
  out << YAML::Key << "scale" << YAML::Value;
  emit_vector(out, m.normalisation.scale);
  out << YAML::EndMap;
}

// How initial and transitions name a model: its action, and for a context-dependent variant
// "<action> after <previous action>".
std::string model_name(const recognition::ActionHmm& a) {
  std::string name(action_name(a.action));
  if (a.after) name += " after " + std::string(action_name(*a.after));
  return name;
}

void emit_hand(YAML::Emitter& out, const CompositeHmm& hmm) {
  out << YAML::BeginMap;
  const auto& actions = hmm.actions;
  out << YAML::Key << "initial" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (std::size_t a = 0; a < actions.size(); ++a) {
    out << YAML::Key << model_name(actions[a]) << YAML::Value
        << hmm.initial[static_cast<Eigen::Index>(a)];
  }
  out << YAML::EndMap;
  out << YAML::Key << "transitions" << YAML::Value << YAML::BeginMap;
  for (std::size_t a = 0; a < actions.size(); ++a) {
    out << YAML::Key << model_name(actions[a]) << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (std::size_t b = 0; b < actions.size(); ++b) {
      const double p =
          hmm.action_transition(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
      if (p > 0) out << YAML::Key << model_name(actions[b]) << YAML::Value << p;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "actions" << YAML::Value << YAML::BeginSeq;
  for (const auto& a : actions) {
    out << YAML::BeginMap << YAML::Key << "action" << YAML::Value
        << std::string(action_name(a.action));
    if (a.after) out << YAML::Key << "after" << YAML::Value << std::string(action_name(*a.after));
    out << YAML::Key << "states" << YAML::Value << YAML::BeginSeq;
    for (const auto& s : a.hmm.states) {
      out << YAML::BeginMap;
      out << YAML::Key << "stay" << YAML::Value << s.stay;
      out << YAML::Key << "next" << YAML::Value << s.next;
      out << YAML::Key << "skip" << YAML::Value << s.skip;
      // Only early-exit states have it, so files of models without them stay as they were.
      if (s.leave > 0) out << YAML::Key << "leave" << YAML::Value << s.leave;
      out << YAML::Key << "mean" << YAML::Value;
      emit_vector(out, s.mean);
      out << YAML::Key << "variance" << YAML::Value;
      emit_vector(out, s.variance);
      // Only mixture states have it; mean and variance above are then the mixture's moments.
      if (!s.mixture.empty()) {
        out << YAML::Key << "mixture" << YAML::Value << YAML::BeginSeq;
        for (const recognition::GaussianComponent& c : s.mixture) {
          out << YAML::BeginMap << YAML::Key << "weight" << YAML::Value << c.weight;
          out << YAML::Key << "mean" << YAML::Value;
          emit_vector(out, c.mean);
          out << YAML::Key << "variance" << YAML::Value;
          emit_vector(out, c.variance);
          out << YAML::EndMap;
        }
        out << YAML::EndSeq;
      }
      out << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
}

double number(const YamlMap& map, const std::string& key, std::string_view what) {
  return yaml_finite_number(map.required(key, what), key, map.file(), what);
}

Eigen::VectorXd vector_of(const YamlMap& map, const std::string& key, int size) {
  const YAML::Node list = map.required(key, "a list of numbers");
  if (!list.IsSequence() || static_cast<int>(list.size()) != size) {
    map.fail(list, key + " is not a list of " + std::to_string(size) + " numbers");
  }
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) {
    v[i] = yaml_finite_number(list[static_cast<std::size_t>(i)], key, map.file(), "a number");
  }
  return v;
}

void check_probability(const YamlMap& map, const YAML::Node& node, double p,
                       const std::string& what) {
  if (p < 0 || p > 1) map.fail(node, what + " is not a probability (expected 0 <= p <= 1)");
}

// A state's mixture: two components or more, positive weights summing to 1.
std::vector<recognition::GaussianComponent> mixture_of(const YamlMap& state, int d) {
  const YAML::Node list = state.required("mixture", kComponentExpected);
  if (!list.IsSequence() || list.size() < 2) {
    state.fail(list, "mixture is not a list of two components or more (leave it out for one)");
  }
  std::vector<recognition::GaussianComponent> components;
  double weights = 0.0;
  for (const YAML::Node& cn : list) {
    const YamlMap cm(cn, state.file(), "mixture component", kComponentExpected);
    recognition::GaussianComponent c;
    c.weight = number(cm, "weight", "a probability");
    if (!(c.weight > 0 && c.weight <= 1)) cm.fail(cn, "weight is not in (0, 1]");
    c.mean = vector_of(cm, "mean", d);
    c.variance = vector_of(cm, "variance", d);
    if ((c.variance.array() <= 0).any()) cm.fail(cn, "variance has a value <= 0");
    weights += c.weight;
    components.push_back(std::move(c));
  }
  if (std::abs(weights - 1.0) > 1e-6) state.fail(list, "the mixture weights do not sum to 1");
  return components;
}

std::vector<std::string> zone_names(const YamlMap& features, const std::string& key) {
  const YAML::Node zones = features.required(key, "a list of zone names");
  if (!zones.IsSequence()) features.fail(zones, key + " is not a list of zone names");
  std::vector<std::string> names;
  for (const YAML::Node& z : zones) {
    names.push_back(yaml_scalar(z, "zone name", features.file(), "a zone name"));
  }
  return names;
}

// An optional true/false field; absent, it keeps what models written before it existed meant.
bool optional_flag(const YamlMap& map, const std::string& key, bool absent) {
  if (!map.has(key)) return absent;
  const YAML::Node flag = map.required(key, "true or false");
  const std::string text = yaml_scalar(flag, key, map.file(), "true or false");
  if (text != "true" && text != "false") map.fail(flag, key + " is not true or false");
  return text == "true";
}

void parse_features(const YamlMap& root, recognition::RecognitionModel& m) {
  const YamlMap features(root.required("features", "the feature definition"), root.file(),
                         "features", kFeaturesExpected);
  m.features.fps = number(features, "fps", "frames per second");
  m.features.smoothing_half_width = features.positive_integer("smoothing_half_width", "frames");
  m.features.max_bridged_gap = features.positive_integer("max_bridged_gap", "frames");
  m.features.left_zones = zone_names(features, "left_zones");
  m.features.right_zones = zone_names(features, "right_zones");
  m.features.zone_dwell = optional_flag(features, "zone_dwell", false);
  if (features.has("zone_dwell_cap_s")) {
    m.features.zone_dwell_cap_s = number(features, "zone_dwell_cap_s", "seconds");
  }
  m.features.zone_dwell_start_at_cap = optional_flag(features, "zone_dwell_start_at_cap", false);
  m.features.zone_rise = optional_flag(features, "zone_rise", false);
  if (features.has("zone_rise_smoothing_s")) {
    m.features.zone_rise_smoothing_s = number(features, "zone_rise_smoothing_s", "seconds");
    if (m.features.zone_rise_smoothing_s < 0.0) {
      features.fail(features.required("zone_rise_smoothing_s", "seconds"),
                    "zone_rise_smoothing_s is negative");
    }
  }
  // Absent in files written before it existed: 0/1 zone activations.
  if (features.has("zone_soft_edge_m")) {
    m.features.zone_soft_edge_m = number(features, "zone_soft_edge_m", "metres");
    if (m.features.zone_soft_edge_m < 0.0) {
      features.fail(features.required("zone_soft_edge_m", "metres"),
                    "zone_soft_edge_m is negative");
    }
  }
  // Absent in files written before the stillness clock existed: no such dimension.
  m.features.stillness = optional_flag(features, "stillness", false);
  for (const auto& [key, value] :
       {std::pair<const char*, double*>{"stillness_radius_m", &m.features.stillness_radius_m},
        {"stillness_cap_s", &m.features.stillness_cap_s},
        {"stillness_smoothing_s", &m.features.stillness_smoothing_s}}) {
    if (!features.has(key)) continue;
    *value = number(features, key, "a number");
    if (*value < 0.0 || (*value == 0.0 && std::string_view(key) != "stillness_smoothing_s")) {
      features.fail(features.required(key, "a number"), std::string(key) + " is out of range");
    }
  }
  m.features.other_hand = optional_flag(features, "other_hand", true);
  const int d = m.features.dimension();
  const YamlMap norm(root.required("normalisation", "{mean, scale}"), root.file(), "normalisation",
                     "{mean, scale}");
  m.normalisation.mean = vector_of(norm, "mean", d);
  m.normalisation.scale = vector_of(norm, "scale", d);
  if ((m.normalisation.scale.array() <= 0).any()) {
    norm.fail(norm.required("scale", "positive numbers"), "scale has a value <= 0");
  }
}

CompositeHmm parse_hand(const YamlMap& hand, const recognition::HandGrammar& grammar,
                        const std::string& side, int d) {
  CompositeHmm m;
  const YAML::Node actions = hand.required("actions", "a list of action HMMs");
  if (!actions.IsSequence() || actions.size() < grammar.actions.size()) {
    hand.fail(actions, side + " actions must list one HMM per grammar action, in its order, " +
                           "each followed by its variants (after: ...) if any");
  }
  std::size_t general = 0;  // grammar actions met so far
  for (std::size_t a = 0; a < actions.size(); ++a) {
    const YamlMap entry(actions[a], hand.file(), "action", "{action, [after,] states: [...]}");
    const std::string name = entry.text("action", "an action name");
    recognition::ActionHmm ah;
    if (entry.has("after")) {
      const std::string after = entry.text("after", "an action name");
      const auto previous = parse_action(after);
      if (general == 0 || name != action_name(grammar.actions[general - 1])) {
        entry.fail(entry.required("action", "an action name"),
                   "variant of '" + name + "' does not follow the HMM of '" + name + "'");
      }
      if (!previous || !grammar.allows(*previous, grammar.actions[general - 1])) {
        entry.fail(entry.required("after", "an action name"),
                   "the grammar does not allow " + after + " -> " + name);
      }
      for (const recognition::ActionHmm& seen : m.actions) {
        if (seen.action == grammar.actions[general - 1] && seen.after == previous) {
          entry.fail(entry.required("after", "an action name"),
                     "a second variant of " + name + " after " + after);
        }
      }
      ah.action = grammar.actions[general - 1];
      ah.after = previous;
    } else {
      if (general >= grammar.actions.size() || name != action_name(grammar.actions[general])) {
        entry.fail(entry.required("action", "an action name"),
                   "action '" + name + "' where the grammar has '" +
                       (general < grammar.actions.size()
                            ? std::string(action_name(grammar.actions[general]))
                            : std::string("no more actions")) +
                       "'");
      }
      ah.action = grammar.actions[general++];
    }
    const YAML::Node states = entry.required("states", "a list of states");
    if (!states.IsSequence() || states.size() == 0) entry.fail(states, "states is empty");
    for (const YAML::Node& sn : states) {
      const YamlMap sm(sn, hand.file(), "state", kStateExpected);
      recognition::GaussianState s;
      s.stay = number(sm, "stay", "a probability");
      s.next = number(sm, "next", "a probability");
      s.skip = number(sm, "skip", "a probability");
      // Files written before early exits existed have no leave: 0, as they meant.
      if (sm.has("leave")) s.leave = number(sm, "leave", "a probability");
      for (const auto& [p, key] :
           {std::pair{s.stay, "stay"}, {s.next, "next"}, {s.skip, "skip"}, {s.leave, "leave"}}) {
        check_probability(sm, sn, p, key);
      }
      if (std::abs(s.stay + s.next + s.skip + s.leave - 1.0) > 1e-6) {
        sm.fail(sn, "stay + next + skip + leave is not 1");
      }
      s.mean = vector_of(sm, "mean", d);
      s.variance = vector_of(sm, "variance", d);
      if ((s.variance.array() <= 0).any()) sm.fail(sn, "variance has a value <= 0");
      // Files written before mixtures existed have one Gaussian per state, as they meant.
      if (sm.has("mixture")) s.mixture = mixture_of(sm, d);
      ah.hmm.states.push_back(std::move(s));
    }
    m.actions.push_back(std::move(ah));
  }
  if (general != grammar.actions.size()) {
    hand.fail(actions, side + " actions must list one HMM per grammar action, in its order");
  }

  const int n = static_cast<int>(m.actions.size());
  auto action_index = [&](const YamlMap& map, const YAML::Node& key_node) {
    const std::string name = yaml_scalar(key_node, "action", map.file(), "an action name");
    for (int i = 0; i < n; ++i) {
      if (model_name(m.actions[i]) == name) return i;
    }
    map.fail(key_node, "'" + name + "' is not an action HMM of the " + side + " hand");
    return -1;
  };
  m.initial = Eigen::VectorXd::Zero(n);
  const YAML::Node initial = hand.required("initial", "{action: probability}");
  if (!initial.IsMap()) hand.fail(initial, "initial is not a mapping of action to probability");
  for (const auto& kv : initial) {
    const int i = action_index(hand, kv.first);
    m.initial[i] = yaml_finite_number(kv.second, "initial", hand.file(), "a probability");
    if (m.initial[i] > 0 && !m.may_start(i)) {
      hand.fail(kv.first, "a variant (after: ...) cannot start a sequence");
    }
  }
  m.action_transition = Eigen::MatrixXd::Zero(n, n);
  const YAML::Node transitions = hand.required("transitions", "{from: {to: probability}}");
  if (!transitions.IsMap()) hand.fail(transitions, "transitions is not a mapping");
  for (const auto& row : transitions) {
    const int from = action_index(hand, row.first);
    if (!row.second.IsMap()) hand.fail(row.second, "a transitions row is not a mapping");
    for (const auto& kv : row.second) {
      const int to = action_index(hand, kv.first);
      if (!m.allows(grammar, from, to)) {
        hand.fail(kv.first, "the grammar does not allow " + model_name(m.actions[from]) + " -> " +
                                model_name(m.actions[to]));
      }
      m.action_transition(from, to) =
          yaml_finite_number(kv.second, "transition", hand.file(), "a probability");
    }
  }
  return m;
}

}  // namespace

void write_model(const std::filesystem::path& file, const recognition::RecognitionModel& model) {
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "handgrid-model/1";
  out << YAML::Key << "grammar" << YAML::Value;
  emit_grammar_hands(out, model.grammar);
  emit_features(out, model);
  out << YAML::Key << "hands" << YAML::Value << YAML::BeginMap;
  for (const auto side : recognition::kBothHands) {
    out << YAML::Key << std::string(recognition::hand_side_name(side)) << YAML::Value;
    emit_hand(out, model.hmm(side));
  }
  out << YAML::EndMap << YAML::EndMap;
  // yaml-cpp writes non-finite doubles as .nan/.inf, which read_model would then refuse.
  const std::string text = out.c_str();
  if (text.find(".nan") != std::string::npos || text.find(".inf") != std::string::npos) {
    throw FormatError(file, 0, "the model holds a number that is not finite (training diverged)");
  }
  std::ofstream f(file);
  f << "# handgrid recognition model (docs/recognition.md): the grammar, the feature definition\n"
       "# and its standardisation (x - mean) / scale, then per hand the composite HMM's initial\n"
       "# and action transition probabilities and each action's left-to-right HMM: per state the\n"
       "# probabilities to stay, move to the next state and skip one (past the last state\n"
       "# leaves the action), and the diagonal Gaussian over the normalised features the hand\n"
       "# observes: its own block of the vector, or with other_hand the whole vector.\n"
    << text << "\n";
  if (!f) throw FormatError(file, 0, "cannot write the model file");
}

recognition::RecognitionModel read_model(const std::filesystem::path& file) {
  const YamlMap root = YamlMap::load(file, kModelExpected);
  const std::string format = root.text("format", "handgrid-model/1");
  if (format != "handgrid-model/1") {
    root.fail(root.required("format", "handgrid-model/1"),
              "format is '" + format + "' (expected handgrid-model/1)");
  }
  recognition::RecognitionModel model;
  model.grammar = parse_grammar_hands(
      YamlMap(root.required("grammar", "the grammar's hands"), file, "grammar", kModelExpected));
  parse_features(root, model);
  const YamlMap hands(root.required("hands", kModelExpected), file, "hands", kModelExpected);
  for (const auto side : recognition::kBothHands) {
    const std::string name(recognition::hand_side_name(side));
    const YamlMap hand(hands.required(name, kHandExpected), file, name + " hand", kHandExpected);
    model.hmm(side) = parse_hand(hand, recognition::hand_grammar(model.grammar, side), name,
                                 model.features.observed_dimension(side));
  }
  return model;
}

}  // namespace handgrid::formats
