// Action vocabulary of the tower task (formats.md) and its grouping into general movements.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace handgrid {

enum class Action {
  idle,
  reach_cube,
  grasp_cube,
  retract_cube,
  reach_bolt,
  grasp_bolt,
  retract_bolt,
  assemble,
};

inline constexpr std::array<Action, 8> kAllActions = {
    Action::idle,       Action::reach_cube, Action::grasp_cube,   Action::retract_cube,
    Action::reach_bolt, Action::grasp_bolt, Action::retract_bolt, Action::assemble,
};

// The paper scores a decoded label as correct when it falls in the same general movement.
enum class GeneralMovement { idle, take_cube, take_bolt, assemble };

std::string_view action_name(Action action);
// Exact, case-sensitive match of the names in formats.md; nullopt for anything else.
std::optional<Action> parse_action(std::string_view name);
GeneralMovement general_movement(Action action);
std::string_view general_movement_name(GeneralMovement movement);

}  // namespace handgrid
