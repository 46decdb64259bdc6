// The pixel layouts the tracker accepts: BGR (recordings), packed YUYV 4:2:2 (V4L2 cameras) and
// planar I420 4:2:0 (decoded MJPEG). Mirrors the camera driver's formats without depending on it.
#pragma once

#include <opencv2/core.hpp>

namespace handgrid::tracker {

enum class ImageFormat {
  bgr,   // CV_8UC3
  yuyv,  // CV_8UC2, bytes Y0 U Y1 V per two pixels
  i420,  // CV_8UC1 of height h * 3 / 2: the Y plane, then U and V at half size
         // (cv::COLOR_YUV2BGR_I420)
};

// Size in pixels of the picture an image of `format` holds (an I420 Mat is 1.5x taller).
cv::Size picture_size(const cv::Mat& image, ImageFormat format);

// Whether `image` has the Mat type and shape of `format` (I420: even sizes, continuous).
bool has_layout(const cv::Mat& image, ImageFormat format);

// BGR picture of `image` through cv::cvtColor (copies when it is BGR already); `bgr` is reused.
void convert_to_bgr(const cv::Mat& image, ImageFormat format, cv::Mat& bgr);

}  // namespace handgrid::tracker
