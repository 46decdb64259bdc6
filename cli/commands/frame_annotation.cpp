// Drawing of masks, volume outline and hands over the camera frames.
#include "cli/commands/frame_annotation.hpp"

#include <opencv2/imgproc.hpp>

#include <array>
#include <utility>

namespace handgrid::cli {
namespace {

const cv::Scalar kVolumeBgr{0, 255, 255};
const cv::Scalar kLeftBgr{255, 128, 0};
const cv::Scalar kRightBgr{0, 0, 255};
const cv::Vec3b kSkinTintBgr{255, 0, 255};

void draw_volume(cv::Mat& canvas, const CameraCalibration& camera, const tracker::GridSpec& grid) {
  std::array<cv::Vec3d, 8> corners;
  for (int k = 0; k < 8; ++k) {
    corners[k] =
        grid.origin_m + cv::Vec3d((k & 1) ? grid.size_m[0] : 0.0, (k & 2) ? grid.size_m[1] : 0.0,
                                  (k & 4) ? grid.size_m[2] : 0.0);
  }
  for (int a = 0; a < 8; ++a) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int b = a | bit;
      if (b == a) continue;
      // A corner behind the camera has no meaningful projection.
      if (to_camera(camera, corners[a])[2] <= 0.0 || to_camera(camera, corners[b])[2] <= 0.0) {
        continue;
      }
      cv::line(canvas, project(camera, corners[a]), project(camera, corners[b]), kVolumeBgr, 1,
               cv::LINE_AA);
    }
  }
}

void draw_hand(cv::Mat& canvas, const CameraCalibration& camera, const tracker::HandEstimate& hand,
               const cv::Scalar& colour, const char* name) {
  if (!hand.valid || to_camera(camera, hand.position_m)[2] <= 0.0) return;
  const cv::Point2d at = project(camera, hand.position_m);
  cv::circle(canvas, at, 10, colour, 2, cv::LINE_AA);
  cv::putText(canvas, name, at + cv::Point2d(12, -12), cv::FONT_HERSHEY_SIMPLEX, 0.6, colour, 2);
}

}  // namespace

cv::Mat annotate_frame_pair(const RigCalibration& rig, const std::vector<cv::Mat>& images,
                            const tracker::HandTracker& tracker,
                            const tracker::TrackedHands& hands) {
  std::vector<cv::Mat> panels;
  for (std::size_t c = 0; c < images.size(); ++c) {
    cv::Mat panel = images[c].clone();
    cv::Mat mask;
    cv::resize(tracker.skin_masks()[c], mask, panel.size(), 0.0, 0.0, cv::INTER_NEAREST);
    for (int y = 0; y < panel.rows; ++y) {
      const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
      cv::Vec3b* p = panel.ptr<cv::Vec3b>(y);
      for (int x = 0; x < panel.cols; ++x) {
        if (m[x] != 0) p[x] = p[x] / 2 + kSkinTintBgr / 2;
      }
    }
    draw_volume(panel, rig.cameras[c], tracker.config().grid);
    draw_hand(panel, rig.cameras[c], hands.left, kLeftBgr, "L");
    draw_hand(panel, rig.cameras[c], hands.right, kRightBgr, "R");
    panels.push_back(std::move(panel));
  }
  cv::Mat canvas;
  cv::hconcat(panels, canvas);
  return canvas;
}

}  // namespace handgrid::cli
