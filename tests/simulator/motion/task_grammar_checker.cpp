// Run-length reading of label sequences against the task grammar.
#include "tests/simulator/motion/task_grammar_checker.hpp"

#include <algorithm>
#include <set>
#include <utility>

namespace handgrid::sim::testing {
namespace {

struct Run {
  Action action;
  std::size_t first;
  std::size_t last;
};

std::vector<Run> runs_of(const std::vector<Action>& labels) {
  std::vector<Run> runs;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (runs.empty() || runs.back().action != labels[i]) {
      runs.push_back({labels[i], i, i});
    } else {
      runs.back().last = i;
    }
  }
  return runs;
}

const std::set<Action>& allowed_after(Action action) {
  static const std::set<Action> after_idle{Action::reach_cube, Action::reach_bolt,
                                           Action::assemble};
  static const std::set<Action> after_reach_cube{Action::grasp_cube};
  static const std::set<Action> after_grasp_cube{Action::retract_cube};
  static const std::set<Action> after_reach_bolt{Action::grasp_bolt};
  static const std::set<Action> after_grasp_bolt{Action::retract_bolt};
  static const std::set<Action> after_retract{Action::assemble, Action::idle};
  static const std::set<Action> after_assemble{Action::idle, Action::reach_cube,
                                               Action::reach_bolt};
  switch (action) {
    case Action::idle:
      return after_idle;
    case Action::reach_cube:
      return after_reach_cube;
    case Action::grasp_cube:
      return after_grasp_cube;
    case Action::retract_cube:
    case Action::retract_bolt:
      return after_retract;
    case Action::reach_bolt:
      return after_reach_bolt;
    case Action::grasp_bolt:
      return after_grasp_bolt;
    case Action::assemble:
      return after_assemble;
  }
  return after_idle;
}

bool is_cube_action(Action action) {
  return action == Action::reach_cube || action == Action::grasp_cube ||
         action == Action::retract_cube;
}

void check_hand(const std::vector<Run>& runs, const std::string& hand, bool left,
                GrammarReport& report) {
  const auto fail = [&](std::size_t frame, const std::string& what) {
    report.violations.push_back(hand + " frame " + std::to_string(frame) + ": " + what);
  };
  if (runs.empty()) return;
  if (runs.front().action != Action::idle) fail(0, "does not start idle");
  if (runs.back().action != Action::idle) fail(runs.back().first, "does not end idle");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& run = runs[i];
    if (left && is_cube_action(run.action)) {
      fail(run.first, "left hand has " + std::string(action_name(run.action)));
    }
    if (i + 1 < runs.size() && allowed_after(run.action).count(runs[i + 1].action) == 0) {
      fail(runs[i + 1].first, std::string(action_name(runs[i + 1].action)) + " after " +
                                  std::string(action_name(run.action)));
    }
  }
}

}  // namespace

GrammarReport check_task_grammar(const std::vector<Action>& left, const std::vector<Action>& right,
                                 int cubes_per_tower) {
  GrammarReport report;
  if (left.size() != right.size()) report.violations.push_back("hands differ in length");
  const std::vector<Run> left_runs = runs_of(left);
  const std::vector<Run> right_runs = runs_of(right);
  check_hand(left_runs, "left", true, report);
  check_hand(right_runs, "right", false, report);

  // Takes in the order they reach the tower: 'C' cube, 'B' bolt.
  std::vector<std::pair<std::size_t, char>> arrivals;
  for (const auto* runs : {&left_runs, &right_runs}) {
    for (const Run& run : *runs) {
      if (run.action == Action::retract_cube) arrivals.emplace_back(run.last, 'C');
      if (run.action == Action::retract_bolt) arrivals.emplace_back(run.last, 'B');
    }
  }
  std::sort(arrivals.begin(), arrivals.end());
  std::size_t i = 0;
  const auto at = [&](std::size_t k) { return std::to_string(arrivals[k].first); };
  while (i < arrivals.size()) {
    if (arrivals[i].second != 'C') {
      report.violations.push_back("tower " + std::to_string(report.towers + 1) +
                                  " does not start with a cube (frame " + at(i) + ")");
      return report;
    }
    ++i;
    for (int cube = 1; cube < cubes_per_tower; ++cube) {
      int bolts = 0;
      while (i < arrivals.size() && arrivals[i].second == 'B') {
        ++bolts;
        ++i;
      }
      report.bolts_per_joint.push_back(bolts);
      if (bolts < 1 || bolts > 5) {
        report.violations.push_back("joint with " + std::to_string(bolts) + " bolts");
      }
      if (i >= arrivals.size()) {
        report.violations.push_back("tower " + std::to_string(report.towers + 1) + " ends after " +
                                    std::to_string(cube) + " cubes");
        return report;
      }
      ++i;  // the cube after the joint
    }
    ++report.towers;
  }
  return report;
}

}  // namespace handgrid::sim::testing
