// One level of the image scale space: the image shrunk by 2^level with area averaging.
#pragma once

#include <opencv2/core.hpp>

namespace handgrid::tracker {

// Size of an image at a scale-space level; odd sizes round up, as cv::pyrDown does.
cv::Size scaled_size(cv::Size full_size_px, int level);

// Pixel coordinates (centres at integers, cv::projectPoints convention) of a full-resolution
// point in the image at `level`, whose size is scaled_size(full_size_px, level).
cv::Point2d to_scaled_pixel(const cv::Point2d& full_px, cv::Size full_size_px, int level);

// Area-averaged downsampling into `scaled`, which is reused when it already has the right size and
// type. Level 0 copies.
void downsample(const cv::Mat& image, int level, cv::Mat& scaled);

}  // namespace handgrid::tracker
