// What the webcam does to the light reaching it: lens softness, vignetting, sRGB encoding and
// read plus shot noise, deterministic per seed, frame and camera.
#pragma once

#include "simulator/render/render_options.hpp"

#include <opencv2/core.hpp>

#include <cstdint>

namespace handgrid::sim {

// linear_rgb: CV_32FC3 radiance, R G B. Returns CV_8UC3 BGR.
cv::Mat expose_image(const cv::Mat& linear_rgb, const RenderOptions& options,
                     std::int64_t frame_index, int camera_index);

}  // namespace handgrid::sim
