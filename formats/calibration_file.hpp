// calibration.yaml: cv::FileStorage YAML with image size and camN_K/D/R/t (formats.md).
#pragma once

#include "algorithms/geometry/camera_model.hpp"

#include <filesystem>
#include <string_view>

namespace handgrid::formats {

// Throws FormatError on a missing file, a missing key or a matrix of the wrong size.
RigCalibration read_calibration(const std::filesystem::path& file);
// Cameras are written as cam0, cam1, ... in the order of rig.cameras.
void write_calibration(const std::filesystem::path& file, const RigCalibration& rig);

// 1-based line on which `key` (e.g. "image_width") starts in a calibration file, 0 when it does
// not; cv::FileStorage gives no lines, so callers use this to point messages at a key.
int calibration_key_line(const std::filesystem::path& file, std::string_view key);

}  // namespace handgrid::formats
