// Format checks and the OpenCV conversions that define what each YUV layout means.
#include "algorithms/tracker/image_format.hpp"

#include <opencv2/imgproc.hpp>

namespace handgrid::tracker {

cv::Size picture_size(const cv::Mat& image, ImageFormat format) {
  if (format == ImageFormat::i420) return {image.cols, image.rows * 2 / 3};
  return image.size();
}

bool has_layout(const cv::Mat& image, ImageFormat format) {
  switch (format) {
    case ImageFormat::bgr:
      return image.type() == CV_8UC3;
    case ImageFormat::yuyv:
      return image.type() == CV_8UC2 && image.cols % 2 == 0;
    case ImageFormat::i420:
      return image.type() == CV_8UC1 && image.isContinuous() && image.cols % 2 == 0 &&
             image.rows % 3 == 0 && (image.rows / 3) % 2 == 0;
  }
  return false;
}

void convert_to_bgr(const cv::Mat& image, ImageFormat format, cv::Mat& bgr) {
  switch (format) {
    case ImageFormat::bgr:
      image.copyTo(bgr);
      return;
    case ImageFormat::yuyv:
      cv::cvtColor(image, bgr, cv::COLOR_YUV2BGR_YUYV);
      return;
    case ImageFormat::i420:
      cv::cvtColor(image, bgr, cv::COLOR_YUV2BGR_I420);
      return;
  }
}

}  // namespace handgrid::tracker
