// Skin model files (handgrid-skin-model/1, docs/skin-model.md): the hue-saturation histogram of
// P(skin | colour) that `handgrid calibrate-skin` learns and the tracker loads instead of its
// built-in default, as YAML a person can read.
#pragma once

#include "algorithms/tracker/skin_model.hpp"

#include <filesystem>
#include <string>

namespace handgrid::formats {

inline constexpr std::string_view kSkinModelFormat = "handgrid-skin-model/1";

// Written to a temporary file beside `file` and renamed over it, so a reader (the daemon at
// start-up) sees the old model or the new one, never half of one. `source` says what the model
// was learned from (kept as a comment field). Throws FormatError naming the file on failure.
void write_skin_model(const std::filesystem::path& file, const tracker::SkinModel& model,
                      const std::string& source);
// Throws FormatError naming the file and line of anything missing or out of range.
tracker::SkinModel read_skin_model(const std::filesystem::path& file);

}  // namespace handgrid::formats
