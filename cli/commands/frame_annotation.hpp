// The picture an integrator aims the cameras by: every camera's frame with its skin mask tinted,
// the volume of interest outlined and the tracked hands marked, side by side.
#pragma once

#include "algorithms/tracker/hand_tracker.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace handgrid::cli {

cv::Mat annotate_frame_pair(const RigCalibration& rig, const std::vector<cv::Mat>& images,
                            const tracker::HandTracker& tracker,
                            const tracker::TrackedHands& hands);

}  // namespace handgrid::cli
