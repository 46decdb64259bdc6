// Integer image kernels of the tracker's hot path, each equal to the OpenCV call it replaces.
// (Integral images are OpenCV's own integer cv::integral to CV_32S: already vectorised and
// allocation-free into a sized output.)
#pragma once

#include <opencv2/core.hpp>

namespace handgrid::tracker {

inline constexpr int kMaxHalvingWidth_px = 4096;

// Halves a CV_8UC3 image of even width (at most kMaxHalvingWidth_px) and height by 2x2 box
// averaging, rounding half up: the same pixels as cv::resize(..., INTER_AREA) to half size. `half`
// is reused when sized.
void halve_bgr(const cv::Mat& bgr, cv::Mat& half);

}  // namespace handgrid::tracker
