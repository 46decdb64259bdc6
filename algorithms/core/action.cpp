// Names and general-movement grouping of the tower task's actions.
#include "algorithms/core/action.hpp"

namespace handgrid {

std::string_view action_name(Action action) {
  switch (action) {
    case Action::idle:
      return "idle";
    case Action::reach_cube:
      return "reach_cube";
    case Action::grasp_cube:
      return "grasp_cube";
    case Action::retract_cube:
      return "retract_cube";
    case Action::reach_bolt:
      return "reach_bolt";
    case Action::grasp_bolt:
      return "grasp_bolt";
    case Action::retract_bolt:
      return "retract_bolt";
    case Action::assemble:
      return "assemble";
  }
  return "idle";
}

std::optional<Action> parse_action(std::string_view name) {
  for (Action action : kAllActions) {
    if (action_name(action) == name) return action;
  }
  return std::nullopt;
}

GeneralMovement general_movement(Action action) {
  switch (action) {
    case Action::reach_cube:
    case Action::grasp_cube:
    case Action::retract_cube:
      return GeneralMovement::take_cube;
    case Action::reach_bolt:
    case Action::grasp_bolt:
    case Action::retract_bolt:
      return GeneralMovement::take_bolt;
    case Action::assemble:
      return GeneralMovement::assemble;
    case Action::idle:
      return GeneralMovement::idle;
  }
  return GeneralMovement::idle;
}

std::string_view general_movement_name(GeneralMovement movement) {
  switch (movement) {
    case GeneralMovement::idle:
      return "idle";
    case GeneralMovement::take_cube:
      return "take_cube";
    case GeneralMovement::take_bolt:
      return "take_bolt";
    case GeneralMovement::assemble:
      return "assemble";
  }
  return "idle";
}

}  // namespace handgrid
