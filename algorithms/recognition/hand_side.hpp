// Which of the worker's hands a model, feature stream or decoded label belongs to.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace handgrid::recognition {

enum class HandSide { left, right };

inline constexpr std::array<HandSide, 2> kBothHands = {HandSide::left, HandSide::right};

inline std::string_view hand_side_name(HandSide hand) {
  return hand == HandSide::left ? "left" : "right";
}

inline std::optional<HandSide> parse_hand_side(std::string_view name) {
  if (name == "left") return HandSide::left;
  if (name == "right") return HandSide::right;
  return std::nullopt;
}

}  // namespace handgrid::recognition
