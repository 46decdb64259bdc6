#include "formats/grammar_file.hpp"

#include "algorithms/recognition/hand_side.hpp"

#include <string>

namespace handgrid::formats {

namespace {

constexpr std::string_view kGrammarExpected =
    "format: handgrid-grammar/1 and hands: {left: ..., right: ...}";
constexpr std::string_view kHandExpected = "{actions: [names], ordered: [[names], ...]}";

std::vector<Action> action_list(const YamlMap& map, const YAML::Node& list,
                                const std::string& what) {
  if (!list.IsSequence()) map.fail(list, what + " is not a list of action names");
  std::vector<Action> actions;
  for (const YAML::Node& item : list) {
    const std::string name = yaml_scalar(item, what, map.file(), "an action name");
    const auto action = parse_action(name);
    if (!action) map.fail(item, "unknown action '" + name + "' in " + what);
    actions.push_back(*action);
  }
  return actions;
}

recognition::HandGrammar parse_hand(const YamlMap& hand, const std::string& side) {
  recognition::HandGrammar g;
  g.actions =
      action_list(hand, hand.required("actions", "a list of action names"), side + " actions");
  if (hand.has("ordered")) {
    const YAML::Node chains = hand.required("ordered", "a list of action chains");
    if (!chains.IsSequence()) hand.fail(chains, side + " ordered is not a list of chains");
    for (const YAML::Node& chain : chains) {
      auto actions = action_list(hand, chain, side + " ordered chain");
      for (const Action a : actions) {
        if (!g.knows(a)) {
          hand.fail(chain, "chain action '" + std::string(action_name(a)) + "' is not in " + side +
                               " actions");
        }
      }
      g.ordered_chains.push_back(std::move(actions));
    }
  }
  return g;
}

void emit_actions(YAML::Emitter& out, const std::vector<Action>& actions) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const Action a : actions) out << std::string(action_name(a));
  out << YAML::EndSeq;
}

}  // namespace

recognition::Grammar parse_grammar_hands(const YamlMap& hands) {
  recognition::Grammar g;
  for (const auto side : recognition::kBothHands) {
    const std::string name(recognition::hand_side_name(side));
    const YamlMap hand(hands.required(name, kHandExpected), hands.file(), name + " hand",
                       kHandExpected);
    (side == recognition::HandSide::left ? g.left : g.right) = parse_hand(hand, name);
  }
  return g;
}

void emit_grammar_hands(YAML::Emitter& out, const recognition::Grammar& grammar) {
  out << YAML::BeginMap;
  for (const auto side : recognition::kBothHands) {
    const auto& g = side == recognition::HandSide::left ? grammar.left : grammar.right;
    out << YAML::Key << std::string(recognition::hand_side_name(side)) << YAML::Value
        << YAML::BeginMap;
    out << YAML::Key << "actions" << YAML::Value;
    emit_actions(out, g.actions);
    out << YAML::Key << "ordered" << YAML::Value << YAML::BeginSeq;
    for (const auto& chain : g.ordered_chains) emit_actions(out, chain);
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndMap;
}

recognition::Grammar read_grammar(const std::filesystem::path& file) {
  const YamlMap root = YamlMap::load(file, kGrammarExpected);
  const std::string format = root.text("format", "handgrid-grammar/1");
  if (format != "handgrid-grammar/1") {
    root.fail(root.required("format", "handgrid-grammar/1"),
              "format is '" + format + "' (expected handgrid-grammar/1)");
  }
  const YamlMap hands(root.required("hands", kGrammarExpected), file, "hands", kGrammarExpected);
  return parse_grammar_hands(hands);
}

}  // namespace handgrid::formats
