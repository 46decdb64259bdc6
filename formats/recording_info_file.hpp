// recording.yaml, the index of a handgrid-recording/1 directory (formats.md).
#pragma once

#include "formats/recording.hpp"

#include <filesystem>

namespace handgrid::formats {

inline constexpr std::string_view kRecordingFormat = "handgrid-recording/1";

// Unknown keys are accepted: formats extend with new optional keys.
RecordingInfo read_recording_info(const std::filesystem::path& file);
// Keys in the order of formats.md; `truth` only when the recording has it.
void write_recording_info(const std::filesystem::path& file, const RecordingInfo& info);

}  // namespace handgrid::formats
