// The moved-camera check with the calibration board laid back at its place on the desk: what
// `handgrid calibrate check` and the console's `selftest` both ask of each camera's image.
#pragma once

#include "algorithms/calibration/aiming.hpp"
#include "algorithms/calibration/board.hpp"
#include "algorithms/calibration/extrinsics.hpp"

#include <opencv2/core.hpp>

#include <optional>

namespace handgrid::calibration {

// The board found in `gray` and its corners compared with where `camera`'s stored calibration
// projects them (check_movement). nullopt when the camera does not see enough of the board to
// tell (fewer than four corners, or no canonical view): the caller asks to lay it back.
std::optional<MovementCheck> check_board_movement(const CameraCalibration& camera,
                                                  const cv::Mat& gray, const BoardSpec& board,
                                                  const DeskBoardPlacement& placement);

}  // namespace handgrid::calibration
