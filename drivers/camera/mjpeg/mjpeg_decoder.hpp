// Decodes a camera's Motion-JPEG frames with libjpeg-turbo straight into the tracker's pixel
// format, shrinking in the DCT domain so that a downsampled frame never costs a full decode.
#pragma once

#include "drivers/camera/camera.hpp"

#include <opencv2/core.hpp>

#include <cstddef>
#include <memory>
#include <stdexcept>

namespace handgrid::drivers {

class MjpegError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Size of a w x h JPEG decoded at 1/scale_denom: libjpeg rounds each side up.
cv::Size mjpeg_scaled_size(cv::Size full_px, int scale_denom);

class MjpegDecoder {
 public:
  MjpegDecoder();
  ~MjpegDecoder();
  MjpegDecoder(const MjpegDecoder&) = delete;
  MjpegDecoder& operator=(const MjpegDecoder&) = delete;

  // Decodes one JPEG image at 1/scale_denom of its size (1, 2, 4 or 8) into `out`, reusing its
  // buffer when the size fits:
  //  - PixelFormat::bgr24: CV_8UC3 BGR.
  //  - PixelFormat::yuv420: I420 planar in one CV_8UC1 Mat of height h*3/2 (Y, then U, then V),
  //    with the BT.601 limited-range levels of cv::COLOR_BGR2YUV_I420; an odd width or height
  //    loses its last column or row.
  // Throws MjpegError on data libjpeg cannot decode (a truncated or corrupt frame).
  void decode(const unsigned char* data, std::size_t size, PixelFormat format, int scale_denom,
              cv::Mat& out);
  // Frames decoded although libjpeg warned about corrupt data (a camera's short frames).
  std::uint64_t warnings() const;

  struct State;  // libjpeg's decompressor and error manager, opaque to users

 private:
  std::unique_ptr<State> state_;
  cv::Mat ycbcr_;  // full-chroma YCbCr scratch for the I420 output
};

}  // namespace handgrid::drivers
