// calibration.yaml: cv::FileStorage YAML with image size and camN_K/D/R/t (formats.md).
#pragma once

#include "algorithms/geometry/camera_model.hpp"

#include <filesystem>

namespace handgrid::formats {

// Throws FormatError on a missing file, a missing key or a matrix of the wrong size.
RigCalibration read_calibration(const std::filesystem::path& file);
void write_calibration(const std::filesystem::path& file, const RigCalibration& rig);

}  // namespace handgrid::formats
