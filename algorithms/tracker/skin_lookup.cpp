// Building the colour-to-skin bit table through the same cv::cvtColor the float path uses, so
// both paths agree on every colour.
#include "algorithms/tracker/skin_lookup.hpp"

#include <opencv2/imgproc.hpp>

namespace handgrid::tracker {

SkinLookup::SkinLookup(const SkinModel& model, float threshold) : bits_((1u << 24) / 64, 0) {
  // One 256x256 plane of (g, r) colours per blue value.
  cv::Mat plane(256, 256, CV_8UC3), hsv;
  for (int b = 0; b < 256; ++b) {
    for (int g = 0; g < 256; ++g) {
      cv::Vec3b* row = plane.ptr<cv::Vec3b>(g);
      for (int r = 0; r < 256; ++r)
        row[r] = cv::Vec3b(static_cast<std::uint8_t>(b), static_cast<std::uint8_t>(g),
                           static_cast<std::uint8_t>(r));
    }
    cv::cvtColor(plane, hsv, cv::COLOR_BGR2HSV);
    for (int g = 0; g < 256; ++g) {
      const cv::Vec3b* row = hsv.ptr<cv::Vec3b>(g);
      for (int r = 0; r < 256; ++r) {
        if (model.probability_hsv(row[r][0], row[r][1], row[r][2]) < threshold) continue;
        const std::uint32_t colour = (static_cast<std::uint32_t>(b) << 16) |
                                     (static_cast<std::uint32_t>(g) << 8) |
                                     static_cast<std::uint32_t>(r);
        bits_[colour >> 6] |= std::uint64_t{1} << (colour & 63);
      }
    }
  }
}

void SkinLookup::mask_bgr(const cv::Mat& bgr, cv::Mat& mask) const {
  CV_Assert(bgr.type() == CV_8UC3);
  mask.create(bgr.size(), CV_8U);
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* in = bgr.ptr<std::uint8_t>(y);
    std::uint8_t* out = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x, in += 3) out[x] = is_skin(in[0], in[1], in[2]) ? 255 : 0;
  }
}

}  // namespace handgrid::tracker
