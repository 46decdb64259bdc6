// actions.csv: decoded actions per input row, written by `handgrid decode` (formats.md).
#pragma once

#include "algorithms/core/action.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace handgrid::formats {

struct ActionRow {
  std::int64_t frame = 0;
  std::int64_t t_us = 0;
  Action left_action = Action::idle;
  Action right_action = Action::idle;
};

std::vector<ActionRow> read_actions(const std::filesystem::path& file);
void write_actions(const std::filesystem::path& file, const std::vector<ActionRow>& rows);

}  // namespace handgrid::formats
